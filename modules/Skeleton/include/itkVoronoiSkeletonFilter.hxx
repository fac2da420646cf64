#ifndef itkVoronoiSkeletonFilter_hxx
#define itkVoronoiSkeletonFilter_hxx

#include "itkVoronoiSkeletonFilter.h"

#include <itkLineCell.h>
#include <itkPolygonCell.h>
#include <itkProgressReporter.h>

#include <algorithm>
#include <exception>
#include <vector>

namespace itk
{
namespace detail
{
/** The skeleton as an itk::Mesh: polygons, then the dangling edges as lines; radius per point,
 * lambda per cell. */
template<typename TMesh>
void SkeletonToMesh(const dciso::VoronoiSkeleton & s, TMesh * output)
{
  using CellType = typename TMesh::CellType;
  using PolygonType = PolygonCell<CellType>;
  using LineType = LineCell<CellType>;
  auto points = TMesh::PointsContainer::New();
  auto pointData = TMesh::PointDataContainer::New();
  points->Reserve(s.NumberOfVertices());
  pointData->Reserve(s.NumberOfVertices());
  for (std::size_t v = 0; v < s.NumberOfVertices(); ++v)
  {
    typename TMesh::PointType p;
    for (unsigned a = 0; a < 3; ++a)
    {
      p[a] = s.points[3 * v + a];
    }
    points->SetElement(v, p);
    pointData->SetElement(v, s.radii[v]);
  }
  auto cells = TMesh::CellsContainer::New();
  auto cellData = TMesh::CellDataContainer::New();
  typename TMesh::CellIdentifier id = 0;
  const std::vector<char> bounds = s.BoundingEdges();
  for (std::size_t f = 0; f < s.NumberOfPolygons(); ++f)
  {
    auto * polygon = new PolygonType;
    for (std::uint64_t k = s.polygonOffsets[f]; k < s.polygonOffsets[f + 1]; ++k)
    {
      polygon->AddPointId(s.polygonVertices[k]);
    }
    cells->InsertElement(id, polygon);
    cellData->InsertElement(id++, s.polygonLambda[f]);
  }
  for (std::size_t e = 0; e < s.NumberOfEdges(); ++e)
  {
    if (!bounds[e])
    {
      auto * line = new LineType;
      line->SetPointId(0, s.edges[e][0]);
      line->SetPointId(1, s.edges[e][1]);
      cells->InsertElement(id, line);
      cellData->InsertElement(id++, s.edgeLambda[e]);
    }
  }
  output->Initialize();
  output->SetCellsAllocationMethod(MeshEnums::MeshClassCellsAllocationMethod::CellsAllocatedDynamicallyCellByCell);
  output->SetPoints(points);
  output->SetPointData(pointData);
  output->SetCells(cells);
  output->SetCellData(cellData);
  dciso::MarkOutputBuffered(output);
}
} // namespace detail

template<typename TMesh>
void VoronoiSkeletonFilter<TMesh>::GenerateData()
{
  const MeshType * input = this->GetInput();
  if (input == nullptr || !m_InnerCells)
  {
    itkExceptionMacro(<< "needs the tetrahedra of InnerDelaunayTetrahedraFilter as input, and its inner cells "
                         "(SetInnerCells)");
  }
  ProgressReporter progress(this, 0, 2);
  std::vector<double> points;
  points.reserve(3 * input->GetNumberOfPoints());
  for (auto it = input->GetPoints()->Begin(); it != input->GetPoints()->End(); ++it)
  {
    points.insert(points.end(), { it.Value()[0], it.Value()[1], it.Value()[2] });
  }
  try
  {
    m_Skeleton =
      std::make_shared<const dciso::VoronoiSkeleton>(dciso::BuildVoronoiSkeleton(*m_InnerCells, points.data()));
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
  progress.CompletedPixel();
  detail::SkeletonToMesh(*m_Skeleton, this->GetOutput());
  progress.CompletedPixel();
}

template<typename TMesh>
void VoronoiSkeletonFilter<TMesh>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "InnerCells: " << (m_InnerCells ? "set" : "none") << std::endl;
  os << indent << "Skeleton: "
     << (m_Skeleton ? std::to_string(m_Skeleton->NumberOfPolygons()) + " polygons" : std::string("none")) << std::endl;
}

template<typename TMesh>
void SkeletonPruningFilter<TMesh>::GenerateData()
{
  if (!m_Skeleton)
  {
    itkExceptionMacro(<< "no skeleton: hand on VoronoiSkeletonFilter::GetSkeleton (SetSkeleton)");
  }
  ProgressReporter progress(this, 0, 1);
  m_AppliedThreshold = m_Threshold >= 0 ? m_Threshold : dciso::DefaultPruningLambda(m_VoxelSize, m_MeanThickness);
  m_Statistics = {};
  m_Pruned = std::make_shared<const dciso::VoronoiSkeleton>(
    dciso::PruneSkeleton(*m_Skeleton, m_Score, m_AppliedThreshold, &m_Statistics, &m_KeptVertices));
  detail::SkeletonToMesh(*m_Pruned, this->GetOutput());
  progress.CompletedPixel();
}

template<typename TMesh>
void SkeletonPruningFilter<TMesh>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Score: " << (m_Score == ScoreType::Lambda ? "lambda" : "angle") << std::endl;
  os << indent << "Threshold: " << m_Threshold << std::endl;
  os << indent << "VoxelSize: " << m_VoxelSize << std::endl;
  os << indent << "MeanThickness: " << m_MeanThickness << std::endl;
  os << indent << "AppliedThreshold: " << m_AppliedThreshold << std::endl;
}
} // namespace itk

#endif
