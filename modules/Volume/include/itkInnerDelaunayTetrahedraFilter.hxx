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
  MeshType * output = this->GetOutput();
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
  std::vector<std::uint32_t> triangles;
  triangles.reserve(3 * input->GetNumberOfCells());
  for (auto it = input->GetCells()->Begin(); it != input->GetCells()->End(); ++it)
  {
    if (it.Value()->GetNumberOfPoints() != 3)
    {
      itkExceptionMacro(<< "the input surface must be made of triangles");
    }
    for (auto id = it.Value()->PointIdsBegin(); id != it.Value()->PointIdsEnd(); ++id)
    {
      triangles.push_back(static_cast<std::uint32_t>(*id));
    }
  }
  std::shared_ptr<dciso::InnerCells> classified;
  try
  {
    classified = dciso::ClassifyInnerCells(*m_DelaunayTriangulation, triangles.data(), triangles.size() / 3);
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
  dciso::FreeStorage(triangles);
  if (m_ReleaseDelaunayTriangulation)
  {
    m_DelaunayTriangulation.reset();
  }
  dciso::KeepOnlyInnerCells(*classified);
  {
    std::vector<double> flat;
    flat.reserve(3 * input->GetNumberOfPoints());
    for (auto it = input->GetPoints()->Begin(); it != input->GetPoints()->End(); ++it)
    {
      for (unsigned a = 0; a < 3; ++a)
      {
        flat.push_back(it.Value()[a]);
      }
    }
    dciso::ComputeCellGeometry(classified->cells, flat.data(), classified->inner.data());
  }
  m_InnerCells = classified;
  progress.CompletedPixel();
  const dciso::InnerCells & inner = *m_InnerCells;
  using CellType = typename MeshType::CellType;
  using TetrahedronType = TetrahedronCell<CellType>;
  auto points = MeshType::PointsContainer::New();
  points->Reserve(input->GetNumberOfPoints());
  for (auto it = input->GetPoints()->Begin(); it != input->GetPoints()->End(); ++it)
  {
    points->SetElement(it.Index(), it.Value());
  }
  const auto cells = dciso::CellBlockContainer<MeshType, TetrahedronType>::New(inner.numberOfInnerCells);
  m_Volume = 0.0;
  typename MeshType::CellIdentifier id = 0;
  for (std::size_t c = 0; c < inner.cells.NumberOfCells(); ++c)
  {
    if (!inner.inner[c])
    {
      continue;
    }
    const std::uint32_t * v = &inner.cells.vertices[4 * c];
    TetrahedronType & tetrahedron = cells->Cell(id++);
    for (int k = 0; k < 4; ++k)
    {
      tetrahedron.SetPointId(k, v[k]);
    }
    const auto & p0 = points->ElementAt(v[0]);
    const auto a = points->ElementAt(v[1]) - p0, b = points->ElementAt(v[2]) - p0, d = points->ElementAt(v[3]) - p0;
    m_Volume +=
      (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0])) /
      6.0;
  }
  m_NumberOfInnerTetrahedra = inner.numberOfInnerCells;
  m_NumberOfOuterTetrahedra = inner.numberOfOuterCells;
  output->Initialize();
  output->SetPoints(points);
  dciso::SetCellBlock(output, cells.GetPointer());
  dciso::MarkOutputBuffered(output);
  progress.CompletedPixel();
}

template<typename TMesh>
void InnerDelaunayTetrahedraFilter<TMesh>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "DelaunayTriangulation: " << (m_DelaunayTriangulation ? "set" : "none") << std::endl;
  os << indent << "ReleaseDelaunayTriangulation: " << m_ReleaseDelaunayTriangulation << std::endl;
  os << indent << "NumberOfInnerTetrahedra: " << m_NumberOfInnerTetrahedra << std::endl;
  os << indent << "NumberOfOuterTetrahedra: " << m_NumberOfOuterTetrahedra << std::endl;
  os << indent << "Volume: " << m_Volume << std::endl;
}
} // namespace itk

#endif
