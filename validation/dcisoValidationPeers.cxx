#include "dcisoValidationPeers.h"

#include <itkBinaryMask3DMeshSource.h>
#include <itkImage.h>
#include <itkMesh.h>
#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMarchingCubes.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace dciso::validation
{
namespace
{
/** The volume with one voxel all round set below the level: index i of `values` is i + 1 here. */
std::vector<float> Padded(const float * values, const std::array<std::size_t, 3> & size, float outside)
{
  const std::size_t nx = size[0] + 2, ny = size[1] + 2, nz = size[2] + 2;
  std::vector<float> out(nx * ny * nz, outside);
  for (std::size_t z = 0; z < size[2]; ++z)
  {
    for (std::size_t y = 0; y < size[1]; ++y)
    {
      std::copy_n(values + size[0] * (y + size[1] * z), size[0], out.begin() + (1 + nx * (y + 1 + ny * (z + 1))));
    }
  }
  return out;
}

/** Index-space points of the padded grid to physical points of the original one. */
std::vector<double> ToPhysical(const std::vector<double> & padded, const IndexToPhysical & geometry)
{
  std::vector<double> out(padded.size());
  for (std::size_t i = 0; i < padded.size(); i += 3)
  {
    const double index[3] = { padded[i] - 1, padded[i + 1] - 1, padded[i + 2] - 1 };
    geometry.Apply(index, &out[i]);
  }
  return out;
}

template<typename TFilter>
void RunVtk(std::vector<float> & padded,
            const std::array<std::size_t, 3> & size,
            double level,
            std::vector<double> & points,
            std::vector<std::uint32_t> & triangles)
{
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(int(size[0] + 2), int(size[1] + 2), int(size[2] + 2));
  auto scalars = vtkSmartPointer<vtkFloatArray>::New();
  scalars->SetArray(padded.data(), vtkIdType(padded.size()), 1);
  data->GetPointData()->SetScalars(scalars);
  auto filter = vtkSmartPointer<TFilter>::New();
  filter->SetInputData(data);
  filter->SetValue(0, level);
  filter->ComputeNormalsOff();
  filter->ComputeScalarsOff();
  filter->Update();
  vtkPolyData * poly = filter->GetOutput();
  points.resize(3 * std::size_t(poly->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    poly->GetPoint(i, &points[3 * std::size_t(i)]);
  }
  auto ids = vtkSmartPointer<vtkIdList>::New();
  poly->GetPolys()->InitTraversal();
  while (poly->GetPolys()->GetNextCell(ids))
  {
    for (vtkIdType k = 0; k < 3; ++k)
    {
      triangles.push_back(static_cast<std::uint32_t>(ids->GetId(k)));
    }
  }
}

void RunBinaryMask(const std::vector<float> & padded,
                   const std::array<std::size_t, 3> & size,
                   double level,
                   std::vector<double> & points,
                   std::vector<std::uint32_t> & triangles)
{
  using MaskType = itk::Image<unsigned char, 3>;
  using MeshType = itk::Mesh<double, 3>;
  auto mask = MaskType::New();
  MaskType::SizeType s;
  for (unsigned a = 0; a < 3; ++a)
  {
    s[a] = size[a] + 2;
  }
  mask->SetRegions(s);
  mask->Allocate();
  for (std::size_t i = 0; i < padded.size(); ++i)
  {
    mask->GetBufferPointer()[i] = padded[i] >= level ? 1 : 0;
  }
  auto source = itk::BinaryMask3DMeshSource<MaskType, MeshType>::New();
  source->SetInput(mask);
  source->SetObjectValue(1);
  source->Update();
  const MeshType * mesh = source->GetOutput();
  points.resize(3 * mesh->GetNumberOfPoints());
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    for (unsigned a = 0; a < 3; ++a)
    {
      points[3 * it.Index() + a] = it.Value()[a];
    }
  }
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    if (it.Value()->GetNumberOfPoints() != 3)
    {
      continue;
    }
    for (auto id = it.Value()->PointIdsBegin(); id != it.Value()->PointIdsEnd(); ++id)
    {
      triangles.push_back(static_cast<std::uint32_t>(*id));
    }
  }
}
} // namespace

std::string ToString(Peer peer)
{
  switch (peer)
  {
    case Peer::MarchingCubes:
      return "vtkMarchingCubes";
    case Peer::FlyingEdges:
      return "vtkFlyingEdges3D";
    case Peer::BinaryMask3DMeshSource:
      return "itk::BinaryMask3DMeshSource";
  }
  return "?";
}

PeerSurface MergeCoincidentPoints(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles)
{
  PeerSurface out;
  std::map<std::array<double, 3>, std::uint32_t> unique;
  std::vector<std::uint32_t> remap(points.size() / 3);
  for (std::size_t i = 0; i < remap.size(); ++i)
  {
    const std::array<double, 3> key{ points[3 * i], points[3 * i + 1], points[3 * i + 2] };
    const auto [it, inserted] = unique.emplace(key, static_cast<std::uint32_t>(out.points.size() / 3));
    if (inserted)
    {
      out.points.insert(out.points.end(), key.begin(), key.end());
    }
    remap[i] = it->second;
  }
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const std::uint32_t a = remap[triangles[t]], b = remap[triangles[t + 1]], c = remap[triangles[t + 2]];
    if (a != b && b != c && a != c)
    {
      out.triangles.insert(out.triangles.end(), { a, b, c });
    }
  }
  return out;
}

PeerSurface ExtractPeerSurface(Peer peer,
                               const float * values,
                               const std::array<std::size_t, 3> & size,
                               double level,
                               const IndexToPhysical & geometry)
{
  const float lowest = *std::min_element(values, values + size[0] * size[1] * size[2]);
  std::vector<float> padded = Padded(values, size, std::min(lowest, static_cast<float>(level)) - 1.0f);
  std::vector<double> points;
  std::vector<std::uint32_t> triangles;
  switch (peer)
  {
    case Peer::MarchingCubes:
      RunVtk<vtkMarchingCubes>(padded, size, level, points, triangles);
      break;
    case Peer::FlyingEdges:
      RunVtk<vtkFlyingEdges3D>(padded, size, level, points, triangles);
      break;
    case Peer::BinaryMask3DMeshSource:
      RunBinaryMask(padded, size, level, points, triangles);
      break;
  }
  PeerSurface merged = MergeCoincidentPoints(ToPhysical(points, geometry), triangles);
  if (geometry.Flips())
  {
    for (std::size_t t = 0; t < merged.triangles.size(); t += 3)
    {
      std::swap(merged.triangles[t + 1], merged.triangles[t + 2]);
    }
  }
  return merged;
}
} // namespace dciso::validation
