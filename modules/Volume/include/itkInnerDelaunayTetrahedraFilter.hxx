#ifndef itkInnerDelaunayTetrahedraFilter_hxx
#define itkInnerDelaunayTetrahedraFilter_hxx

#include "itkInnerDelaunayTetrahedraFilter.h"

#include "dcisoCellBlock.h"
#include "dcisoLargeArrayAllocator.h"

#include <itkProgressReporter.h>
#include <itkTetrahedronCell.h>

#include <exception>
#include <vector>

namespace itk
{
template<typename TMesh>
void InnerDelaunayTetrahedraFilter<TMesh>::GenerateData()
{
  const MeshType * input = this->GetInput();
  if (input == nullptr)
  {
    itkExceptionMacro(<< "no input surface");
  }
  if (!m_DelaunayTriangulation)
  {
    itkExceptionMacro(<< "no Delaunay triangulation: hand on the one of DelaunayConformingIsoSurfaceFilter "
                         "(GetDelaunayTriangulation), in conforming mode");
  }
  ProgressReporter progress(this, 0, 2);
  // dciso::ComputeInnerTetrahedra's steps, with the points copied only once the triangulation is
  // let go: the copy (24 bytes per vertex) then does not add to the stage's peak.
  std::shared_ptr<dciso::InnerCells> classified;
  // Read first: an input that is not made of triangles leaves the filter its triangulation.
  std::vector<std::uint32_t> triangles = SurfaceTriangles(input);
  std::shared_ptr<const dciso::DelaunayTriangulation> delaunay = m_DelaunayTriangulation;
  if (m_ReleaseDelaunayTriangulation)
  {
    m_DelaunayTriangulation.reset(); // freed once classified, if nothing else holds it
  }
  try
  {
    classified = dciso::ClassifyInnerCells(*delaunay, triangles.data(), triangles.size() / 3);
    dciso::FreeStorage(triangles);
    delaunay.reset();
    std::vector<double> points;
    points.reserve(3 * input->GetNumberOfPoints());
    for (auto it = input->GetPoints()->Begin(); it != input->GetPoints()->End(); ++it)
    {
      points.insert(points.end(), { it.Value()[0], it.Value()[1], it.Value()[2] });
    }
    dciso::CompleteInnerCells(*classified, points.data());
    m_Volume = dciso::InnerCellsVolume(*classified, points.data());
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
  m_InnerCells = classified;
  m_NumberOfInnerTetrahedra = classified->numberOfInnerCells;
  m_NumberOfOuterTetrahedra = classified->numberOfOuterCells;
  progress.CompletedPixel();
  MakeOutput(input);
  progress.CompletedPixel();
}

template<typename TMesh>
std::vector<std::uint32_t> InnerDelaunayTetrahedraFilter<TMesh>::SurfaceTriangles(const MeshType * input)
{
  std::vector<std::uint32_t> triangles;
  triangles.reserve(3 * input->GetNumberOfCells());
  for (auto it = input->GetCells()->Begin(); it != input->GetCells()->End(); ++it)
  {
    if (it.Value()->GetNumberOfPoints() != 3)
    {
      itkGenericExceptionMacro(<< "the input surface must be made of triangles");
    }
    for (auto id = it.Value()->PointIdsBegin(); id != it.Value()->PointIdsEnd(); ++id)
    {
      triangles.push_back(static_cast<std::uint32_t>(*id));
    }
  }
  return triangles;
}

template<typename TMesh>
void InnerDelaunayTetrahedraFilter<TMesh>::MakeOutput(const MeshType * input)
{
  MeshType * output = this->GetOutput();
  const dciso::InnerCells & inner = *m_InnerCells;
  using CellType = typename MeshType::CellType;
  using TetrahedronType = TetrahedronCell<CellType>;
  auto points = MeshType::PointsContainer::New();
  points->Reserve(input->GetNumberOfPoints());
  for (auto it = input->GetPoints()->Begin(); it != input->GetPoints()->End(); ++it)
  {
    points->SetElement(it.Index(), it.Value());
  }
  output->Initialize();
  output->SetPoints(points);
  if (m_BuildTetrahedronCells)
  {
    const auto cells = dciso::CellBlockContainer<MeshType, TetrahedronType>::New(inner.numberOfInnerCells);
    typename MeshType::CellIdentifier id = 0;
    for (std::size_t c = 0; c < inner.cells.NumberOfCells(); ++c)
    {
      if (inner.inner[c])
      {
        TetrahedronType & tetrahedron = cells->Cell(id++);
        for (int k = 0; k < 4; ++k)
        {
          tetrahedron.SetPointId(k, inner.cells.vertices[4 * c + k]);
        }
      }
    }
    dciso::SetCellBlock(output, cells.GetPointer());
  }
  dciso::MarkOutputBuffered(output);
}

template<typename TMesh>
void InnerDelaunayTetrahedraFilter<TMesh>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "DelaunayTriangulation: " << (m_DelaunayTriangulation ? "set" : "none") << std::endl;
  os << indent << "ReleaseDelaunayTriangulation: " << m_ReleaseDelaunayTriangulation << std::endl;
  os << indent << "BuildTetrahedronCells: " << m_BuildTetrahedronCells << std::endl;
  os << indent << "NumberOfInnerTetrahedra: " << m_NumberOfInnerTetrahedra << std::endl;
  os << indent << "NumberOfOuterTetrahedra: " << m_NumberOfOuterTetrahedra << std::endl;
  os << indent << "Volume: " << m_Volume << std::endl;
}
} // namespace itk

#endif
