#ifndef itkDelaunayConformingIsoSurfaceFilter_hxx
#define itkDelaunayConformingIsoSurfaceFilter_hxx

#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include "dcisoCellBlock.h"
#include "dcisoResourceChecks.h"

#include <itkMultiThreaderBase.h>
#include <itkTriangleCell.h>

#include <stdexcept>

namespace itk
{
template<typename TInputImage, typename TOutputMesh>
DelaunayConformingIsoSurfaceFilter<TInputImage, TOutputMesh>::DelaunayConformingIsoSurfaceFilter()
{
  this->SetNumberOfRequiredInputs(1);
}

template<typename TInputImage, typename TOutputMesh>
void DelaunayConformingIsoSurfaceFilter<TInputImage, TOutputMesh>::SetConnectednessPair(const std::string & pair)
{
  try
  {
    this->SetConnectednessPair(dciso::ParseConnectednessPair(pair));
  }
  catch (const std::invalid_argument & e)
  {
    itkExceptionMacro(<< e.what());
  }
}

template<typename TInputImage, typename TOutputMesh>
void DelaunayConformingIsoSurfaceFilter<TInputImage, TOutputMesh>::GenerateData()
{
  const InputImageType * input = this->GetInput();
  OutputMeshType * output = this->GetOutput();
  if (input == nullptr)
  {
    itkExceptionMacro(<< "no input image");
  }
  const auto region = input->GetBufferedRegion();
  if (region != input->GetLargestPossibleRegion())
  {
    itkExceptionMacro(<< "the whole image must be buffered");
  }

  // Index -> physical: p = origin + D * diag(spacing) * index, computed once by dciso::IndexToPhysical.
  std::array<std::array<double, 3>, 3> direction;
  for (unsigned i = 0; i < 3; ++i)
  {
    for (unsigned j = 0; j < 3; ++j)
    {
      direction[i][j] = input->GetDirection()[i][j];
    }
  }
  dciso::IsoSurfaceMesh surface;
  bool flipped = false;
  try
  {
    dciso::CheckDirectionIsOrthogonal(direction);
    dciso::IsoSurfaceParameters parameters;
    parameters.level = m_Level;
    parameters.pair = m_ConnectednessPair;
    parameters.mode = m_TriangulationMode;
    parameters.selectLabel = m_SelectLabel;
    parameters.label = m_Label;
    std::array<double, 3> spacing, origin;
    for (unsigned i = 0; i < 3; ++i)
    {
      spacing[i] = input->GetSpacing()[i];
      origin[i] = input->GetOrigin()[i];
    }
    parameters.geometry = dciso::IndexToPhysical(origin, spacing, direction);
    flipped = parameters.geometry.Flips();
    const auto size = region.GetSize();
    const std::array<std::size_t, 3> dimensions{ size[0], size[1], size[2] };
    this->GetMultiThreader()->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
    surface = dciso::ExtractConformingIsoSurface<InputPixelType>(
      input->GetBufferPointer(), dimensions, parameters, this->GetMultiThreader(), this);
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
  m_NumberOfSurfaceCubes = surface.surfaceCubes;
  m_NumberOfTubes = surface.tubes;
  m_NumberOfTieTriangles = surface.tieTriangles;
  m_NumberOfTriangulationFailures = surface.triangulationFailures;
  m_NumberOfConformingLoops = surface.conformingLoops;
  m_NumberOfNonConformingLoops = surface.residualNonConformingLoops;
  m_NumberOfSteinerPoints = surface.steinerPoints;
  m_NumberOfMergedPatches = surface.mergedPatches;
  m_NumberOfSubdividedPatches = surface.subdividedPatches;
  m_NumberOfCornerRingRepairs = surface.cornerRingRepairs;
  m_NumberOfMergesWithNewPoints = surface.mergesWithNewPoints;
  m_NumberOfUntangledLoops = surface.untangledLoops;
  m_NumberOfSubdivisionPointsTakenBack = surface.subdivisionPointsTakenBack;
  m_NumberOfEdgeSplits = surface.edgeSplits;
  m_NumberOfDelaunayFacets = surface.conformity.facets;
  m_ConformingSeconds = surface.conformingSeconds;
  m_TriangulationSeconds = surface.triangulationSeconds;
  m_RefinementSeconds = surface.refinementSeconds;
  m_DelaunayTriangulation = surface.delaunay;
  if (m_NumberOfNonConformingLoops > 0)
  {
    itkWarningMacro(<< m_NumberOfNonConformingLoops << " loop(s) kept triangles that are not Delaunay facets after "
                    << surface.refinementRounds << " refinement rounds");
  }

  using PointType = typename OutputMeshType::PointType;
  using CellType = typename OutputMeshType::CellType;
  using TriangleType = TriangleCell<CellType>;
  const std::size_t numberOfPoints = surface.NumberOfPoints();
  const std::size_t numberOfTriangles = surface.NumberOfTriangles();

  auto points = OutputMeshType::PointsContainer::New();
  // Written through the vector itself: SetElement marks the container modified on every call.
  auto & pointVector = points->CastToSTLContainer();
  pointVector.resize(numberOfPoints);
  for (std::size_t v = 0; v < numberOfPoints; ++v)
  {
    // Already physical: the very doubles the Delaunay triangulation holds.
    const double * q = &surface.points[3 * v];
    PointType & p = pointVector[v];
    for (unsigned i = 0; i < 3; ++i)
    {
      p[i] = q[i];
    }
  }
  dciso::FreeStorage(surface.points);
  const auto cells = dciso::CellBlockContainer<OutputMeshType, TriangleType>::New(numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    TriangleType & triangle = cells->Cell(t);
    const std::uint32_t * ids = &surface.triangles[3 * t];
    triangle.SetPointId(0, ids[0]);
    triangle.SetPointId(1, flipped ? ids[2] : ids[1]);
    triangle.SetPointId(2, flipped ? ids[1] : ids[2]);
  }
  output->Initialize();
  output->SetPoints(points);
  dciso::SetCellBlock(output, cells.GetPointer());
  dciso::MarkOutputBuffered(output);
}

template<typename TInputImage, typename TOutputMesh>
void DelaunayConformingIsoSurfaceFilter<TInputImage, TOutputMesh>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Level: " << m_Level << std::endl;
  os << indent << "ConnectednessPair: " << m_ConnectednessPair << std::endl;
  os << indent << "TriangulationMode: " << m_TriangulationMode << std::endl;
  os << indent << "SelectLabel: " << m_SelectLabel << std::endl;
  os << indent << "Label: " << m_Label << std::endl;
  os << indent << "NumberOfSurfaceCubes: " << m_NumberOfSurfaceCubes << std::endl;
  os << indent << "NumberOfTubes: " << m_NumberOfTubes << std::endl;
  os << indent << "NumberOfTieTriangles: " << m_NumberOfTieTriangles << std::endl;
  os << indent << "NumberOfTriangulationFailures: " << m_NumberOfTriangulationFailures << std::endl;
  os << indent << "NumberOfConformingLoops: " << m_NumberOfConformingLoops << std::endl;
  os << indent << "NumberOfNonConformingLoops: " << m_NumberOfNonConformingLoops << std::endl;
  os << indent << "NumberOfSteinerPoints: " << m_NumberOfSteinerPoints << std::endl;
  os << indent << "NumberOfMergedPatches: " << m_NumberOfMergedPatches << std::endl;
  os << indent << "NumberOfSubdividedPatches: " << m_NumberOfSubdividedPatches << std::endl;
  os << indent << "NumberOfCornerRingRepairs: " << m_NumberOfCornerRingRepairs << std::endl;
  os << indent << "NumberOfMergesWithNewPoints: " << m_NumberOfMergesWithNewPoints << std::endl;
  os << indent << "NumberOfUntangledLoops: " << m_NumberOfUntangledLoops << std::endl;
  os << indent << "NumberOfSubdivisionPointsTakenBack: " << m_NumberOfSubdivisionPointsTakenBack << std::endl;
  os << indent << "NumberOfEdgeSplits: " << m_NumberOfEdgeSplits << std::endl;
  os << indent << "NumberOfDelaunayFacets: " << m_NumberOfDelaunayFacets << std::endl;
}
} // namespace itk

#endif
