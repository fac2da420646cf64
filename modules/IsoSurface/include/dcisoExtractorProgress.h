#ifndef dcisoExtractorProgress_h
#define dcisoExtractorProgress_h

// The extractor's parallel loops and the progress of its phases, shared with the Conformity
// module's conforming step (which runs inside the extraction).
#include "dcisoIndexToPhysical.h"

#include <itkMultiThreaderBase.h>
#include <itkProcessObject.h>
#include <itkProgressTransformer.h>

#include <algorithm>
#include <array>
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

/** Points converted to physical coordinates per parallel task: large enough that a task costs
 * more than its scheduling. */
constexpr std::size_t PointsPerTask = 1 << 16;

/** Index coordinates to physical ones with the one IndexToPhysical::Apply, in parallel; `index`
 * and `physical` may be the same array (each point is copied before it is converted). The
 * extractor's output and the conforming step's triangulation get the same doubles from it. */
inline void ToPhysical(const IndexToPhysical & geometry,
                       const double * index,
                       double * physical,
                       std::size_t n,
                       itk::MultiThreaderBase * threader)
{
  ForEach(threader,
          (n + PointsPerTask - 1) / PointsPerTask,
          [&](std::size_t task)
          {
            for (std::size_t v = task * PointsPerTask; v < std::min(n, (task + 1) * PointsPerTask); ++v)
            {
              const std::array<double, 3> point{ index[3 * v], index[3 * v + 1], index[3 * v + 2] };
              geometry.Apply(point.data(), physical + 3 * v);
            }
          });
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
