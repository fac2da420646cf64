#ifndef itkVoronoiSkeletonFilter_h
#define itkVoronoiSkeletonFilter_h

#include "dcisoInnerCells.h"
#include "dcisoMeshTypes.h"
#include "dcisoVoronoiSkeleton.h"

#include <itkMeshToMeshFilter.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace itk
{
/** \class VoronoiSkeletonFilter
 * \brief The skeleton of section 4 of Attali & Lachaud: the Voronoi dual of the inner Delaunay
 * elements of a conforming surface.
 *
 * Input: the tetrahedra of InnerDelaunayTetrahedraFilter (their points are the surface's), and
 * its classified cells (SetInnerCells). Output: the circumcentres of the inner cells (point data:
 * the ball radius; cospherical cells give one point), the Voronoi polygons dual to the Delaunay
 * edges whose cells are all inner, each ordered around its edge, then the dangling Voronoi edges
 * as line cells; cell data: lambda, the generating points' distance (mm). GetSkeleton hands on
 * the whole complex with its generating pairs and both scores, for SkeletonPruningFilter. Its
 * Euler characteristic equals the solid's.
 *
 * \ingroup DcisoSkeleton
 */
template<typename TMesh = dciso::SurfaceMesh>
class ITK_TEMPLATE_EXPORT VoronoiSkeletonFilter : public MeshToMeshFilter<TMesh, TMesh>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(VoronoiSkeletonFilter);

  using Self = VoronoiSkeletonFilter;
  using Superclass = MeshToMeshFilter<TMesh, TMesh>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  using MeshType = TMesh;

  itkNewMacro(Self);
  itkTypeMacro(VoronoiSkeletonFilter, MeshToMeshFilter);

  /** The cells of InnerDelaunayTetrahedraFilter::GetInnerCells (required). */
  void SetInnerCells(std::shared_ptr<const dciso::InnerCells> cells)
  {
    m_InnerCells = std::move(cells);
    this->Modified();
  }
  std::shared_ptr<const dciso::VoronoiSkeleton> GetSkeleton() const { return m_Skeleton; }

protected:
  VoronoiSkeletonFilter() = default;
  ~VoronoiSkeletonFilter() override = default;
  void GenerateData() override;
  void PrintSelf(std::ostream & os, Indent indent) const override;

private:
  std::shared_ptr<const dciso::InnerCells> m_InnerCells;
  std::shared_ptr<const dciso::VoronoiSkeleton> m_Skeleton;
};

/** \class SkeletonPruningFilter
 * \brief Pruning by collapses (Attali and Montanvert): peels, in order of increasing score, only
 * polygons with a free edge and dangling edges with a free end that score below the threshold, so
 * that the skeleton keeps its homotopy type.
 *
 * Input: the output of VoronoiSkeletonFilter and its skeleton (SetSkeleton). Score: lambda (mm,
 * the default) or the angle (degrees). Threshold: a value, or below 0 (the default) for
 * dciso::DefaultPruningLambda(VoxelSize, MeanThickness); give the object's mean local thickness
 * (dciso::SummarizeThickness) so that thin plates are not peeled off.
 *
 * \ingroup DcisoSkeleton
 */
template<typename TMesh = dciso::SurfaceMesh>
class ITK_TEMPLATE_EXPORT SkeletonPruningFilter : public MeshToMeshFilter<TMesh, TMesh>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(SkeletonPruningFilter);

  using Self = SkeletonPruningFilter;
  using Superclass = MeshToMeshFilter<TMesh, TMesh>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  using MeshType = TMesh;
  using ScoreType = dciso::PruningScore;

  itkNewMacro(Self);
  itkTypeMacro(SkeletonPruningFilter, MeshToMeshFilter);

  void SetSkeleton(std::shared_ptr<const dciso::VoronoiSkeleton> skeleton)
  {
    m_Skeleton = std::move(skeleton);
    this->Modified();
  }
  itkSetMacro(Score, ScoreType);
  itkGetConstMacro(Score, ScoreType);
  /** mm for lambda, degrees for the angle; below 0: the default lambda for VoxelSize. */
  itkSetMacro(Threshold, double);
  itkGetConstMacro(Threshold, double);
  /** The image's largest spacing (mm), for the default threshold. */
  itkSetMacro(VoxelSize, double);
  itkGetConstMacro(VoxelSize, double);
  /** The object's mean local thickness (mm), which caps the default threshold; none by default. */
  itkSetMacro(MeanThickness, double);
  itkGetConstMacro(MeanThickness, double);

  std::shared_ptr<const dciso::VoronoiSkeleton> GetPrunedSkeleton() const { return m_Pruned; }
  const dciso::PruningStatistics & GetStatistics() const { return m_Statistics; }
  /** One flag per vertex of the input skeleton, 1 if the pruning kept it: with the input
   * skeleton's dciso::RasterizeMedialBalls, dciso::CoveredByKeptBalls gives the pruned skeleton's
   * union of balls without painting it again. */
  const std::vector<std::uint8_t> & GetKeptVertices() const { return m_KeptVertices; }
  /** The threshold the last update used. */
  itkGetConstMacro(AppliedThreshold, double);

protected:
  SkeletonPruningFilter() = default;
  ~SkeletonPruningFilter() override = default;
  void GenerateData() override;
  void PrintSelf(std::ostream & os, Indent indent) const override;

private:
  std::shared_ptr<const dciso::VoronoiSkeleton> m_Skeleton;
  std::shared_ptr<const dciso::VoronoiSkeleton> m_Pruned;
  std::vector<std::uint8_t> m_KeptVertices;
  ScoreType m_Score{ ScoreType::Lambda };
  double m_Threshold{ -1.0 };
  double m_VoxelSize{ 1.0 };
  double m_MeanThickness{ HUGE_VAL };
  double m_AppliedThreshold{ 0.0 };
  dciso::PruningStatistics m_Statistics;
};
} // namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkVoronoiSkeletonFilter.hxx"
#endif

namespace itk
{
extern template class VoronoiSkeletonFilter<dciso::SurfaceMesh>;
extern template class SkeletonPruningFilter<dciso::SurfaceMesh>;
} // namespace itk

#endif
