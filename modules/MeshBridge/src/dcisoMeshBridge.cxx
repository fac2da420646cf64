#include "dcisoMeshBridge.h"

#include "dcisoAtomicOutput.h"
#include "dcisoMeshFormats.h"

#include <itkPolygonCell.h>
#include <itkTetrahedronCell.h>
#include <itkTriangleCell.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLWriter.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace dciso
{
namespace
{
using CellType = OutputMesh::CellType;

vtkSmartPointer<vtkPoints> ToVtkPoints(const OutputMesh * mesh)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh->GetNumberOfPoints()));
  vtkIdType i = 0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it, ++i)
  {
    if (it.Index() != static_cast<OutputMesh::PointIdentifier>(i))
    {
      throw std::runtime_error("mesh point ids must be contiguous from 0");
    }
    const auto & p = it.Value();
    points->SetPoint(i, p[0], p[1], p[2]);
  }
  return points;
}

void AddPointData(const OutputMesh * mesh, const std::string & name, vtkDataSet * data)
{
  const auto * pointData = mesh->GetPointData();
  if (pointData == nullptr || pointData->Size() == 0)
  {
    return;
  }
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfTuples(static_cast<vtkIdType>(mesh->GetNumberOfPoints()));
  array->Fill(0.0);
  for (auto it = pointData->Begin(); it != pointData->End(); ++it)
  {
    array->SetValue(static_cast<vtkIdType>(it.Index()), it.Value());
  }
  data->GetPointData()->AddArray(array);
  data->GetPointData()->SetActiveScalars(name.c_str());
}

std::runtime_error WriteError(const std::string & path, const std::string & why)
{
  return std::runtime_error("cannot write mesh '" + path + "': " + why);
}

template<typename TReader>
vtkSmartPointer<vtkDataSet> ReadWith(const std::string & path)
{
  auto reader = vtkSmartPointer<TReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkDataSet * output = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (output == nullptr || output->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("cannot read mesh '" + path + "': no points were read");
  }
  return output;
}
} // namespace

vtkSmartPointer<vtkPolyData> ToPolyData(const OutputMesh * mesh, const std::string & pointDataName)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(ToVtkPoints(mesh));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(static_cast<vtkIdType>(mesh->GetNumberOfCells()), 3 * mesh->GetNumberOfCells());
  std::vector<vtkIdType> ids;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    const CellType * cell = it.Value();
    if (cell->GetDimension() != 2)
    {
      throw std::runtime_error("vtkPolyData holds surface cells only; write volume meshes as .vtu");
    }
    ids.assign(cell->PointIdsBegin(), cell->PointIdsEnd());
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  poly->SetPolys(polys);
  AddPointData(mesh, pointDataName, poly);
  return poly;
}

vtkSmartPointer<vtkUnstructuredGrid> ToUnstructuredGrid(const OutputMesh * mesh, const std::string & pointDataName)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(ToVtkPoints(mesh));
  // Exactly: Allocate(cells) reserves one id per cell, and the ids then grow by doubling (twice
  // the tetrahedra's connectivity at once, on the way).
  vtkIdType connectivity = 0;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    connectivity += static_cast<vtkIdType>(it.Value()->GetNumberOfPoints());
  }
  grid->AllocateExact(static_cast<vtkIdType>(mesh->GetNumberOfCells()), connectivity);
  std::vector<vtkIdType> ids;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    const CellType * cell = it.Value();
    ids.assign(cell->PointIdsBegin(), cell->PointIdsEnd());
    int type = VTK_POLYGON;
    switch (cell->GetType())
    {
      case itk::CellGeometryEnum::TRIANGLE_CELL:
        type = VTK_TRIANGLE;
        break;
      case itk::CellGeometryEnum::TETRAHEDRON_CELL:
        type = VTK_TETRA;
        break;
      case itk::CellGeometryEnum::LINE_CELL:
        type = VTK_LINE;
        break;
      case itk::CellGeometryEnum::VERTEX_CELL:
        type = VTK_VERTEX;
        break;
      default:
        type = VTK_POLYGON;
    }
    grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
  }
  AddPointData(mesh, pointDataName, grid);
  return grid;
}

OutputMesh::Pointer FromPolyData(vtkPolyData * poly)
{
  auto mesh = OutputMesh::New();
  auto points = OutputMesh::PointsContainer::New();
  points->Reserve(static_cast<OutputMesh::PointIdentifier>(poly->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    OutputMesh::PointType q;
    poly->GetPoint(i, p);
    q[0] = p[0];
    q[1] = p[1];
    q[2] = p[2];
    points->SetElement(static_cast<OutputMesh::PointIdentifier>(i), q);
  }
  mesh->SetPoints(points);
  auto ids = vtkSmartPointer<vtkIdList>::New();
  vtkCellArray * polys = poly->GetPolys();
  OutputMesh::CellIdentifier cellId = 0;
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
  {
    CellType::CellAutoPointer cell;
    if (ids->GetNumberOfIds() == 3)
    {
      cell.TakeOwnership(new itk::TriangleCell<CellType>);
    }
    else
    {
      cell.TakeOwnership(new itk::PolygonCell<CellType>(static_cast<unsigned>(ids->GetNumberOfIds())));
    }
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      cell->SetPointId(static_cast<int>(k), static_cast<OutputMesh::PointIdentifier>(ids->GetId(k)));
    }
    mesh->SetCell(cellId++, cell);
  }
  if (vtkDataArray * array = poly->GetPointData()->GetArray(0))
  {
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      mesh->SetPointData(static_cast<OutputMesh::PointIdentifier>(i), array->GetComponent(i, 0));
    }
  }
  return mesh;
}

namespace
{
/** The XML writers: appended data, zlib at level 1. On the bone phantom 256^3 (2.4 M points) that
 * writes in 4.0 s instead of 8.7 s at VTK's default level, for 72.5 MB instead of 67.1 MB (LZ4:
 * 2.0 s, 130 MB). */
int WriteXml(vtkXMLWriter * writer, const char * file)
{
  writer->SetFileName(file);
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);
  return writer->Write();
}
} // namespace

namespace
{
/** The unstructured grid of `points` (and their point data) with cells of `corners` vertices of
 * VTK type `type`, from flat vertex ids: what ToUnstructuredGrid builds from ITK's cells. */
vtkSmartPointer<vtkUnstructuredGrid> FlatGrid(const OutputMesh * points,
                                              const std::uint32_t * vertices,
                                              std::size_t numberOfCells,
                                              int corners,
                                              int type)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(ToVtkPoints(points));
  grid->AllocateExact(static_cast<vtkIdType>(numberOfCells), corners * static_cast<vtkIdType>(numberOfCells));
  vtkIdType ids[4];
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    std::copy_n(vertices + corners * c, corners, ids);
    grid->InsertNextCell(type, corners, ids);
  }
  AddPointData(points, "PointData", grid);
  return grid;
}

/** Throws unless WriteMesh knows the format of `path`; returns its extension. */
std::string MeshExtension(const std::string & path)
{
  const std::string ext = LowerCaseExtension(path);
  const auto & known = SupportedMeshExtensions();
  if (std::find(known.begin(), known.end(), ext) == known.end())
  {
    throw WriteError(path, "unknown mesh format '" + ext + "' (use .vtp, .vtu, .vtk, .obj, .ply, .stl or .off)");
  }
  return ext;
}

/** Writes `poly` to `file` in a surface format (any of SupportedMeshExtensions but .vtu); 1 if
 * the writer succeeded (the formats of dcisoMeshFormats.h throw instead). */
int WritePolyDataAs(vtkPolyData * poly, const std::string & ext, const char * file)
{
  if (ext == ".vtp")
  {
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetInputData(poly);
    return WriteXml(writer, file);
  }
  if (ext == ".vtk")
  {
    auto writer = vtkSmartPointer<vtkPolyDataWriter>::New();
    writer->SetInputData(poly);
    writer->SetFileName(file);
    writer->SetFileTypeToBinary();
    return writer->Write();
  }
  if (ext == ".stl")
  {
    auto writer = vtkSmartPointer<vtkSTLWriter>::New();
    writer->SetInputData(poly);
    writer->SetFileName(file);
    writer->SetFileTypeToBinary();
    return writer->Write();
  }
  if (ext == ".obj")
  {
    formats::WriteObj(poly, file);
  }
  else if (ext == ".ply")
  {
    formats::WritePly(poly, file);
  }
  else
  {
    formats::WriteOff(poly, file);
  }
  return 1;
}

/** Writes an unstructured grid as .vtu or a polydata in its format, atomically. */
void WriteAtomically(const std::string & path,
                     const std::string & ext,
                     const std::function<vtkSmartPointer<vtkUnstructuredGrid>()> & grid,
                     const std::function<vtkSmartPointer<vtkPolyData>()> & poly)
{
  AtomicOutput output(path);
  const char * file = output.TemporaryPath().c_str();
  int ok = 1;
  if (ext == ".vtu")
  {
    auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    writer->SetInputData(grid());
    ok = WriteXml(writer, file);
  }
  else
  {
    ok = WritePolyDataAs(poly(), ext, file);
  }
  if (ok != 1)
  {
    throw WriteError(path, "VTK could not write the file");
  }
  output.Commit();
}
} // namespace

void WriteTetrahedra(const OutputMesh * points,
                     const std::uint32_t * vertices,
                     std::size_t numberOfCells,
                     const std::string & path)
{
  if (LowerCaseExtension(path) != ".vtu")
  {
    throw WriteError(path, "tetrahedra are written as .vtu");
  }
  WriteAtomically(
    path, ".vtu", [&] { return FlatGrid(points, vertices, numberOfCells, 4, VTK_TETRA); }, nullptr);
}

void WriteTriangles(const OutputMesh * points,
                    const std::uint32_t * vertices,
                    std::size_t numberOfTriangles,
                    const std::string & path)
{
  const std::string ext = MeshExtension(path);
  auto poly = [&]
  {
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(ToVtkPoints(points));
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    polys->AllocateExact(static_cast<vtkIdType>(numberOfTriangles), 3 * static_cast<vtkIdType>(numberOfTriangles));
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      const vtkIdType ids[3]{ vertices[3 * t], vertices[3 * t + 1], vertices[3 * t + 2] };
      polys->InsertNextCell(3, ids);
    }
    out->SetPolys(polys);
    AddPointData(points, "PointData", out);
    return out;
  };
  WriteAtomically(
    path, ext, [&] { return FlatGrid(points, vertices, numberOfTriangles, 3, VTK_TRIANGLE); }, poly);
}

void WritePolyData(vtkPolyData * poly, const std::string & path)
{
  const std::string ext = MeshExtension(path);
  if (ext == ".vtu")
  {
    throw WriteError(path, "a polydata is written as .vtp, .vtk, .obj, .ply, .stl or .off");
  }
  WriteAtomically(path, ext, nullptr, [&] { return vtkSmartPointer<vtkPolyData>(poly); });
}

const std::vector<std::string> & SupportedMeshExtensions()
{
  static const std::vector<std::string> extensions{ ".vtp", ".vtu", ".vtk", ".obj", ".ply", ".stl", ".off" };
  return extensions;
}

void WriteMesh(const OutputMesh * mesh, const std::string & path, const std::string & pointDataName)
{
  WriteAtomically(
    path,
    MeshExtension(path),
    [&] { return ToUnstructuredGrid(mesh, pointDataName); },
    [&] { return ToPolyData(mesh, pointDataName); });
}

OutputMesh::Pointer ReadMesh(const std::string & path)
{
  if (!std::filesystem::exists(path))
  {
    throw std::runtime_error("cannot read mesh '" + path + "': no such file");
  }
  const std::string ext = LowerCaseExtension(path);
  vtkSmartPointer<vtkPolyData> poly;
  if (ext == ".off")
  {
    poly = formats::ReadOff(path);
  }
  else if (ext == ".vtu")
  {
    auto grid = ReadWith<vtkXMLUnstructuredGridReader>(path);
    // Surface cells only: keep cell order and point ids.
    poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(vtkUnstructuredGrid::SafeDownCast(grid)->GetPoints());
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    auto ids = vtkSmartPointer<vtkIdList>::New();
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      grid->GetCellPoints(c, ids);
      polys->InsertNextCell(ids);
    }
    poly->SetPolys(polys);
    poly->GetPointData()->ShallowCopy(grid->GetPointData());
  }
  else
  {
    vtkSmartPointer<vtkDataSet> data;
    if (ext == ".vtp")
      data = ReadWith<vtkXMLPolyDataReader>(path);
    else if (ext == ".vtk")
      data = ReadWith<vtkPolyDataReader>(path);
    else if (ext == ".obj")
      data = formats::ReadObj(path);
    else if (ext == ".ply")
      data = formats::ReadPly(path);
    else if (ext == ".stl")
      data = ReadWith<vtkSTLReader>(path);
    else
      throw std::runtime_error("cannot read mesh '" + path + "': unknown mesh format '" + ext + "'");
    poly = vtkPolyData::SafeDownCast(data);
  }
  if (poly == nullptr || poly->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("cannot read mesh '" + path + "': no points were read");
  }
  return FromPolyData(poly);
}

} // namespace dciso
