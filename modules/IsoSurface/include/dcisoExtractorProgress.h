#ifndef dcisoExtractorProgress_h
#define dcisoExtractorProgress_h

// The extractor's parallel loops and the progress of its phases, shared with the Conformity
// module's conforming step (which runs inside the extraction).
#include <itkMultiThreaderBase.h>
#include <itkProcessObject.h>
#include <itkProgressTransformer.h>

#include <cstddef>
#include <memory>

namespace dciso
{
/** Runs f(i) for i in [0, n), on the threader when there is one. */
template<typename F>
void ForEach(itk::MultiThreaderBase * threader, std::size_t n, F && f, itk::ProcessObject * progress = nullptr)
{
  if (n == 0)
  {
    return;
  }
  if (threader == nullptr)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      f(i);
    }
    return;
  }
  threader->ParallelizeArray(
    0, n, [&f](itk::SizeValueType i) { f(static_cast<std::size_t>(i)); }, progress);
}

/** Where each phase of the conforming mode ends on the progress scale: its share of the whole,
 * measured on the bone phantom at 256^3, one thread (27.3 s: the hull surface about 1 s, the
 * triangulation with its facet index 23.6 s, the cubes' facet programme under 1 s, the Steiner
 * refinement 1.8 s). Hull mode is the surface alone, 0 to 1. The triangulation has no progress of
 * its own (CGAL's insertion): the bar stands at SurfaceEnd during it, then moves on. */
struct ConformingProgress
{
  static constexpr float SurfaceEnd = 0.04f;
  static constexpr float TriangulationEnd = 0.90f;
  static constexpr float CubesEnd = 0.93f;
  static constexpr float RefinementEnd = 0.99f;
};

/** A sub-range [start, end] of `filter`'s progress for one phase, or nothing without a filter. */
class ProgressPhase
{
public:
  ProgressPhase(float start, float end, itk::ProcessObject * filter)
  {
    if (filter)
    {
      m_Transformer = std::make_unique<itk::ProgressTransformer>(start, end, filter);
    }
  }
  itk::ProcessObject * Get() const { return m_Transformer ? m_Transformer->GetProcessObject() : nullptr; }

private:
  std::unique_ptr<itk::ProgressTransformer> m_Transformer;
};

inline void ReportProgress(itk::ProcessObject * filter, float progress)
{
  if (filter)
  {
    filter->UpdateProgress(progress);
  }
}

} // namespace dciso

#endif
