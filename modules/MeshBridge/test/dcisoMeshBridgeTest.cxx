#include "dcisoMeshBridge.h"

#include <itkTetrahedronCell.h>
#include <itkTriangleCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

namespace fs = std::filesystem;
using dciso::OutputMesh;

namespace
{
/** An octahedron with irrational-looking coordinates and a point datum per vertex. */
OutputMesh::Pointer Octahedron()
{
  auto mesh = OutputMesh::New();
  const double v[6][3] = { { 1.1234567891, 0, 0 }, { -1, 0.1, 0 },        { 0, 1.25, 0 },
                           { 0, -1, 0.3 },         { 0, 0, 1.987654321 }, { 0.2, 0, -1 } };
  for (int i = 0; i < 6; ++i)
  {
    OutputMesh::PointType p;
    p[0] = v[i][0];
    p[1] = v[i][1];
    p[2] = v[i][2];
    mesh->SetPoint(i, p);
    mesh->SetPointData(i, 0.5 + i);
  }
  const int faces[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 },
                            { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  for (int f = 0; f < 8; ++f)
  {
    OutputMesh::CellType::CellAutoPointer cell;
    cell.TakeOwnership(new itk::TriangleCell<OutputMesh::CellType>);
    for (int k = 0; k < 3; ++k)
    {
      cell->SetPointId(k, faces[f][k]);
    }
    mesh->SetCell(f, cell);
  }
  return mesh;
}

/** A file's bytes. */
std::string Bytes(const std::string & path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/** Triangles as cyclically canonical triples of rounded coordinates: independent of point order. */
std::multiset<std::vector<long long>> Geometry(const OutputMesh * mesh, double resolution)
{
  std::multiset<std::vector<long long>> triangles;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    std::vector<std::vector<long long>> corners;
    for (auto id = it.Value()->PointIdsBegin(); id != it.Value()->PointIdsEnd(); ++id)
    {
      const auto p = mesh->GetPoint(*id);
      corners.push_back(
        { std::llround(p[0] / resolution), std::llround(p[1] / resolution), std::llround(p[2] / resolution) });
    }
    const auto first = std::min_element(corners.begin(), corners.end()) - corners.begin();
    std::vector<long long> key;
    for (std::size_t k = 0; k < corners.size(); ++k)
    {
      const auto & c = corners[(first + k) % corners.size()];
      key.insert(key.end(), c.begin(), c.end());
    }
    triangles.insert(key);
  }
  return triangles;
}
} // namespace

TEST(MeshBridge, EveryFormatRoundTripsPointsAndCells)
{
  const fs::path dir = fs::temp_directory_path() / "dciso-meshbridge-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto mesh = Octahedron();
  const std::map<std::string, double> resolution{ { ".vtp", 1e-12 }, { ".vtu", 1e-12 }, { ".vtk", 1e-12 },
                                                  { ".off", 1e-12 }, { ".obj", 1e-5 },  { ".ply", 1e-6 },
                                                  { ".stl", 1e-6 } };
  for (const auto & ext : dciso::SupportedMeshExtensions())
  {
    const std::string path = (dir / ("octahedron" + ext)).string();
    dciso::WriteMesh(mesh, path, "radius");
    const auto back = dciso::ReadMesh(path);
    EXPECT_EQ(back->GetNumberOfPoints(), 6u) << ext;
    EXPECT_EQ(back->GetNumberOfCells(), 8u) << ext;
    EXPECT_EQ(Geometry(back, resolution.at(ext)), Geometry(mesh, resolution.at(ext))) << ext;
    if (ext == ".vtp" || ext == ".vtu" || ext == ".vtk")
    {
      double value = 0;
      ASSERT_TRUE(back->GetPointData(3, &value)) << ext;
      EXPECT_DOUBLE_EQ(value, 3.5) << ext;
    }
  }
  EXPECT_EQ(dciso::ToUnstructuredGrid(mesh)->GetNumberOfCells(), 8);
  EXPECT_EQ(dciso::ToPolyData(mesh)->GetNumberOfPolys(), 8);
}

TEST(MeshBridge, TetrahedraFromFlatIdsWriteTheFileTheirItkCellsWrite)
{
  // The octahedron cut into four tetrahedra around its axis 4-5: written from flat ids (what
  // `dciso volume` does, without ITK's cells) and from itk::TetrahedronCell cells, the same bytes.
  const fs::path dir = fs::temp_directory_path() / "dciso-meshbridge-tetrahedra";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto points = Octahedron();
  const std::vector<std::uint32_t> flat{ 0, 2, 4, 5, 2, 1, 4, 5, 1, 3, 4, 5, 3, 0, 4, 5 };
  auto cells = OutputMesh::New();
  cells->SetPoints(points->GetPoints());
  cells->SetPointData(points->GetPointData());
  for (std::size_t c = 0; c < 4; ++c)
  {
    OutputMesh::CellType::CellAutoPointer cell;
    cell.TakeOwnership(new itk::TetrahedronCell<OutputMesh::CellType>);
    for (int k = 0; k < 4; ++k)
    {
      cell->SetPointId(k, flat[4 * c + k]);
    }
    cells->SetCell(c, cell);
  }
  const std::string fromCells = (dir / "cells.vtu").string(), fromFlat = (dir / "flat.vtu").string();
  dciso::WriteMesh(cells, fromCells);
  dciso::WriteTetrahedra(points, flat.data(), 4, fromFlat);
  EXPECT_GT(Bytes(fromFlat).size(), 0u);
  EXPECT_EQ(Bytes(fromFlat), Bytes(fromCells));
  const auto back = dciso::ReadMesh(fromFlat);
  ASSERT_EQ(back->GetNumberOfCells(), 4u);
  std::vector<std::uint32_t> ids;
  for (auto it = back->GetCells()->Begin(); it != back->GetCells()->End(); ++it)
  {
    ids.insert(ids.end(), it.Value()->PointIdsBegin(), it.Value()->PointIdsEnd());
  }
  EXPECT_EQ(ids, flat);
  EXPECT_THROW(dciso::WriteTetrahedra(points, flat.data(), 4, (dir / "flat.vtp").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "flat.vtp"));
}

TEST(MeshBridge, TrianglesFromFlatIdsWriteTheFileTheirItkCellsWrite)
{
  // What `dciso run` does with the surface once ITK's cells are released: in every format, the
  // same bytes as WriteMesh writes from itk::TriangleCell cells, point data included.
  const fs::path dir = fs::temp_directory_path() / "dciso-meshbridge-triangles";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto cells = Octahedron();
  auto points = OutputMesh::New();
  points->SetPoints(cells->GetPoints());
  points->SetPointData(cells->GetPointData());
  std::vector<std::uint32_t> flat;
  for (auto it = cells->GetCells()->Begin(); it != cells->GetCells()->End(); ++it)
  {
    flat.insert(flat.end(), it.Value()->PointIdsBegin(), it.Value()->PointIdsEnd());
  }
  ASSERT_EQ(flat.size(), 24u);
  for (const std::string & ext : dciso::SupportedMeshExtensions())
  {
    SCOPED_TRACE(ext);
    const std::string fromCells = (dir / ("cells" + ext)).string(), fromFlat = (dir / ("flat" + ext)).string();
    dciso::WriteMesh(cells, fromCells);
    dciso::WriteTriangles(points, flat.data(), 8, fromFlat);
    EXPECT_GT(Bytes(fromFlat).size(), 0u);
    EXPECT_EQ(Bytes(fromFlat), Bytes(fromCells));
  }
  EXPECT_EQ(Geometry(dciso::ReadMesh((dir / "flat.vtp").string()), 1e-9), Geometry(cells, 1e-9));
  EXPECT_THROW(dciso::WriteTriangles(points, flat.data(), 8, (dir / "flat.xyz").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "flat.xyz"));
}

TEST(MeshBridge, PolyDataKeepsItsLinesPolygonsAndCellData)
{
  // How `dciso skeleton` writes: polygons and dangling edges with a score per cell.
  const fs::path dir = fs::temp_directory_path() / "dciso-meshbridge-polydata";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (const auto & p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0.5 }, { 2, 2, 2 } })
  {
    points->InsertNextPoint(p.data());
  }
  poly->SetPoints(points);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType line[2]{ 2, 4 };
  lines->InsertNextCell(2, line);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType quad[4]{ 0, 1, 2, 3 };
  polys->InsertNextCell(4, quad);
  poly->SetLines(lines);
  poly->SetPolys(polys);
  auto score = vtkSmartPointer<vtkDoubleArray>::New();
  score->SetName("lambda");
  score->InsertNextValue(0.25); // the line (VTK orders cell data as vertices, lines, polygons)
  score->InsertNextValue(1.5);
  poly->GetCellData()->AddArray(score);
  for (const char * ext : { ".vtp", ".vtk" })
  {
    const std::string path = (dir / (std::string("k") + ext)).string();
    dciso::WritePolyData(poly, path);
    vtkSmartPointer<vtkPolyData> back;
    if (std::string(ext) == ".vtp")
    {
      auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      reader->SetFileName(path.c_str());
      reader->Update();
      back = reader->GetOutput();
    }
    else
    {
      auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
      reader->SetFileName(path.c_str());
      reader->Update();
      back = reader->GetOutput();
    }
    ASSERT_EQ(back->GetNumberOfPoints(), 5) << ext;
    EXPECT_EQ(back->GetNumberOfLines(), 1) << ext;
    EXPECT_EQ(back->GetNumberOfPolys(), 1) << ext;
    vtkDataArray * lambda = back->GetCellData()->GetArray("lambda");
    ASSERT_NE(lambda, nullptr) << ext;
    EXPECT_EQ(lambda->GetTuple1(0), 0.25) << ext;
    EXPECT_EQ(lambda->GetTuple1(1), 1.5) << ext;
  }
  EXPECT_THROW(dciso::WritePolyData(poly, (dir / "k.vtu").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "k.vtu"));
}

TEST(MeshBridge, FailedWritesLeaveNoFile)
{
  const fs::path dir = fs::temp_directory_path() / "dciso-meshbridge-fail";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto mesh = Octahedron();
  EXPECT_THROW(dciso::WriteMesh(mesh, (dir / "a.xyz").string()), std::runtime_error);
  EXPECT_THROW(dciso::WriteMesh(mesh, (dir / "missing" / "a.vtp").string()), std::runtime_error);
  EXPECT_THROW(dciso::ReadMesh((dir / "none.vtp").string()), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(MeshBridge, DoubleFormatsKeepEveryBitOfTheCoordinates)
{
  // The Delaunay triangulation is built on the doubles the filter writes; rounding them (to float,
  // or to too few decimal digits) can move a point across a sphere and break a facet. Every
  // format that can hold doubles must give back the same bits, in the same order.
  const auto mesh = Octahedron();
  const fs::path dir = fs::temp_directory_path() / "dciso-bridge-precision";
  fs::create_directories(dir);
  for (const char * ext : { ".vtp", ".vtu", ".vtk", ".ply", ".obj", ".off" })
  {
    SCOPED_TRACE(ext);
    const std::string path = (dir / (std::string("octahedron") + ext)).string();
    dciso::WriteMesh(mesh, path);
    const auto back = dciso::ReadMesh(path);
    ASSERT_EQ(back->GetNumberOfPoints(), mesh->GetNumberOfPoints());
    ASSERT_EQ(back->GetNumberOfCells(), mesh->GetNumberOfCells());
    for (OutputMesh::PointIdentifier i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(back->GetPoint(i)[k], mesh->GetPoint(i)[k]) << "point " << i << " axis " << k;
      }
    }
  }
  fs::remove_all(dir);
}

TEST(MeshBridge, ReadsAsciiAndBigEndianPlyFromOtherWriters)
{
  const fs::path dir = fs::temp_directory_path() / "dciso-bridge-ply";
  fs::create_directories(dir);
  const std::string ascii = (dir / "a.ply").string();
  {
    std::ofstream out(ascii);
    out << "ply\nformat ascii 1.0\ncomment from another tool\nelement vertex 3\nproperty float x\n"
           "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
           "property list uchar uint vertex_index\nend_header\n0.5 0 0 255\n0 1 0 0\n0 0 2.25 7\n3 0 1 2\n";
  }
  const auto a = dciso::ReadMesh(ascii);
  ASSERT_EQ(a->GetNumberOfPoints(), 3u);
  EXPECT_EQ(a->GetPoint(2)[2], 2.25);
  EXPECT_EQ(a->GetNumberOfCells(), 1u);
  const std::string big = (dir / "b.ply").string();
  {
    std::ofstream out(big, std::ios::binary);
    out << "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
           "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](const void * p, int n)
    {
      const auto * b = static_cast<const unsigned char *>(p);
      for (int i = n - 1; i >= 0; --i)
        out.put(static_cast<char>(b[i]));
    };
    const double v[9] = { 0.1, 0, 0, 0, 1.0 / 3, 0, 0, 0, 2.0 / 7 };
    for (double x : v)
      put(&x, 8);
    const unsigned char three = 3;
    out.put(static_cast<char>(three));
    for (std::int32_t id : { 0, 1, 2 })
      put(&id, 4);
  }
  const auto b = dciso::ReadMesh(big);
  ASSERT_EQ(b->GetNumberOfPoints(), 3u);
  EXPECT_EQ(b->GetPoint(1)[1], 1.0 / 3);
  EXPECT_EQ(b->GetPoint(2)[2], 2.0 / 7);
  fs::remove_all(dir);
}
