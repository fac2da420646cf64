// dciso-check-written-mesh: checks a written surface file with other libraries' code only.
//
// The file is read by CGAL's readers (.off .obj .ply .stl) or VTK's (.vtp .vtu .vtk), never by
// dciso. Its points are triangulated again by a fresh CGAL Delaunay_triangulation_3 (exact
// predicates), and every triangle is looked up with is_facet. Area, signed enclosed volume, Euler
// characteristic and edge-manifoldness are computed here too, so that a test (or a reviewer) can
// compare them with a run on another direction matrix, and the elements' shape (edge lengths here,
// angles and radius ratios by VTK's vtkMeshQuality), to compare with a report's. Nothing of the
// toolkit is linked: this is the check "triangulate the written points again" that anyone can run.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMeshQuality.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;

struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  /** The tetrahedra of a .vtu volume mesh (VTK_TETRA cells), kept apart from the polygons. */
  std::vector<std::array<vtkIdType, 4>> tetrahedra;
  std::string pointType{ "double" };
};

std::string Extension(const std::string & path)
{
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

template<typename TReader>
bool ReadWithVtk(const std::string & path, Soup & soup)
{
  auto reader = vtkSmartPointer<TReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPointSet * data = vtkPointSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (data == nullptr || data->GetPoints() == nullptr)
  {
    return false;
  }
  soup.pointType = data->GetPoints()->GetDataType() == VTK_DOUBLE ? "double" : "float";
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    soup.points.emplace_back(p[0], p[1], p[2]);
  }
  auto ids = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    data->GetCellPoints(c, ids);
    if (data->GetCellType(c) == VTK_TETRA)
    {
      soup.tetrahedra.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) });
      continue;
    }
    std::vector<std::size_t> polygon;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      polygon.push_back(static_cast<std::size_t>(ids->GetId(k)));
    }
    soup.polygons.push_back(polygon);
  }
  return true;
}

bool Read(const std::string & path, Soup & soup)
{
  const std::string ext = Extension(path);
  if (ext == ".off")
    return CGAL::IO::read_OFF(path, soup.points, soup.polygons);
  if (ext == ".obj")
    return CGAL::IO::read_OBJ(path, soup.points, soup.polygons);
  if (ext == ".ply")
    return CGAL::IO::read_PLY(path, soup.points, soup.polygons);
  if (ext == ".stl")
  {
    soup.pointType = "float";
    std::vector<std::array<std::size_t, 3>> triangles;
    if (!CGAL::IO::read_STL(path, soup.points, triangles))
      return false;
    for (const auto & t : triangles)
      soup.polygons.push_back({ t[0], t[1], t[2] });
    return true;
  }
  if (ext == ".vtp")
    return ReadWithVtk<vtkXMLPolyDataReader>(path, soup);
  if (ext == ".vtu")
    return ReadWithVtk<vtkXMLUnstructuredGridReader>(path, soup);
  if (ext == ".vtk")
    return ReadWithVtk<vtkPolyDataReader>(path, soup);
  std::cerr << "dciso-check-written-mesh: unknown format '" << ext << "'\n";
  return false;
}

struct Measures
{
  std::size_t triangles{ 0 }, facets{ 0 }, otherCells{ 0 }, distinctPoints{ 0 };
  long long euler{ 0 };
  bool edgeManifold{ true }, oriented{ true };
  double area{ 0 }, volume{ 0 };
};

/** 1 if two triangles of the soup cross (CGAL's self-intersection test on the mesh the soup makes),
 * 0 if none do, -1 if the soup is not a polygon mesh (not oriented, or not a manifold). */
int SelfIntersecting(const Soup & soup)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons))
  {
    return -1;
  }
  CGAL::Surface_mesh<Point> mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  return PMP::does_self_intersect(mesh) ? 1 : 0;
}

/** VTK's vtkMeshQuality (Verdict) on the soup's triangles and tetrahedra: the smallest and largest
 * triangle angle, the smallest dihedral angle and the largest radius ratio of the tetrahedra
 * (degrees; 0 where there is no such cell), and the shortest and longest edge, measured here. */
struct Shape
{
  double minAngle{ 0 }, maxAngle{ 0 }, minDihedral{ 0 }, maxRadiusRatio{ 0 };
  double shortestEdge{ HUGE_VAL }, longestEdge{ 0 };
};

/** The statistic `component` (0 the minimum, 2 the maximum) of vtkMeshQuality's field array
 * `name` after `configure` chose the measure. */
template<typename Configure>
double Quality(vtkUnstructuredGrid * grid, const char * name, int component, Configure && configure)
{
  auto quality = vtkSmartPointer<vtkMeshQuality>::New();
  quality->SetInputData(grid);
  configure(quality.Get());
  quality->Update();
  vtkDataArray * a = quality->GetOutput()->GetFieldData()->GetArray(name);
  return a != nullptr && a->GetComponent(0, 4) > 0 ? a->GetComponent(0, component) : 0.0;
}

Shape MeasureShape(const Soup & soup)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const Point & p : soup.points)
  {
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);
  Shape s;
  auto edge = [&](std::size_t a, std::size_t b)
  {
    const double length = std::sqrt(CGAL::squared_distance(soup.points[a], soup.points[b]));
    s.shortestEdge = std::min(s.shortestEdge, length);
    s.longestEdge = std::max(s.longestEdge, length);
  };
  for (const auto & polygon : soup.polygons)
  {
    if (polygon.size() == 3)
    {
      const vtkIdType ids[3] = { vtkIdType(polygon[0]), vtkIdType(polygon[1]), vtkIdType(polygon[2]) };
      grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
      for (int k = 0; k < 3; ++k)
        edge(polygon[k], polygon[(k + 1) % 3]);
    }
  }
  for (const auto & t : soup.tetrahedra)
  {
    grid->InsertNextCell(VTK_TETRA, 4, t.data());
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        edge(std::size_t(t[i]), std::size_t(t[j]));
  }
  s.shortestEdge = s.shortestEdge == HUGE_VAL ? 0 : s.shortestEdge;
  s.minAngle =
    Quality(grid, "Mesh Triangle Quality", 0, [](vtkMeshQuality * q) { q->SetTriangleQualityMeasureToMinAngle(); });
  s.maxAngle =
    Quality(grid, "Mesh Triangle Quality", 2, [](vtkMeshQuality * q) { q->SetTriangleQualityMeasureToMaxAngle(); });
  s.minDihedral =
    Quality(grid, "Mesh Tetrahedron Quality", 0, [](vtkMeshQuality * q) { q->SetTetQualityMeasureToMinAngle(); });
  s.maxRadiusRatio =
    Quality(grid, "Mesh Tetrahedron Quality", 2, [](vtkMeshQuality * q) { q->SetTetQualityMeasureToRadiusRatio(); });
  return s;
}

Measures Measure(const Soup & soup)
{
  Measures m;
  // A fresh triangulation of the points as read; coincident points (a float format can merge
  // two) share one vertex.
  std::vector<std::pair<Point, std::size_t>> input;
  for (std::size_t i = 0; i < soup.points.size(); ++i)
  {
    input.emplace_back(soup.points[i], i);
  }
  Delaunay delaunay(input.begin(), input.end());
  std::vector<Delaunay::Vertex_handle> vertexOf(soup.points.size());
  for (auto v = delaunay.finite_vertices_begin(); v != delaunay.finite_vertices_end(); ++v)
  {
    vertexOf[v->info()] = v;
  }
  for (std::size_t i = 0; i < soup.points.size(); ++i)
  {
    if (vertexOf[i] == Delaunay::Vertex_handle())
    {
      vertexOf[i] = delaunay.nearest_vertex(soup.points[i]);
    }
  }
  m.distinctPoints = delaunay.number_of_vertices();
  std::map<std::pair<std::size_t, std::size_t>, int> directedEdges;
  for (const auto & polygon : soup.polygons)
  {
    if (polygon.size() != 3)
    {
      ++m.otherCells;
      continue;
    }
    ++m.triangles;
    const auto a = vertexOf[polygon[0]], b = vertexOf[polygon[1]], c = vertexOf[polygon[2]];
    Delaunay::Cell_handle cell;
    int i = 0, j = 0, k = 0;
    if (a != b && b != c && a != c && delaunay.is_facet(a, b, c, cell, i, j, k))
    {
      ++m.facets;
    }
    const Point & p = soup.points[polygon[0]];
    const Point & q = soup.points[polygon[1]];
    const Point & r = soup.points[polygon[2]];
    const auto n = CGAL::cross_product(q - p, r - p);
    m.area += 0.5 * std::sqrt(n.squared_length());
    m.volume += CGAL::scalar_product(p - CGAL::ORIGIN, CGAL::cross_product(q - CGAL::ORIGIN, r - CGAL::ORIGIN)) / 6.0;
    for (int e = 0; e < 3; ++e)
    {
      ++directedEdges[{ polygon[e], polygon[(e + 1) % 3] }];
    }
  }
  std::size_t edges = 0;
  for (const auto & [edge, count] : directedEdges)
  {
    const auto reverse = directedEdges.find({ edge.second, edge.first });
    const int back = reverse == directedEdges.end() ? 0 : reverse->second;
    m.oriented = m.oriented && count == 1 && back == 1;
    m.edgeManifold = m.edgeManifold && count + back == 2;
    edges += edge.first < edge.second || reverse == directedEdges.end() ? 1 : 0;
  }
  m.euler =
    static_cast<long long>(m.distinctPoints) - static_cast<long long>(edges) + static_cast<long long>(m.triangles);
  return m;
}
} // namespace

int main(int argc, char * argv[])
{
  if (argc < 2 || std::string(argv[1]) == "--help")
  {
    std::cerr << "usage: dciso-check-written-mesh MESH...\n"
                 "Reads each mesh with CGAL's or VTK's reader, triangulates its points with a fresh CGAL\n"
                 "Delaunay_triangulation_3 and prints, one line per file: the triangles, how many are Delaunay\n"
                 "facets, area, signed volume, Euler characteristic, orientation, and whether two triangles\n"
                 "cross (1, 0, or -1 when the file is not a polygon mesh); then the shortest and longest edge, and\n"
                 "VTK's vtkMeshQuality: the smallest and largest triangle angle, and for a .vtu of tetrahedra their\n"
                 "number, smallest dihedral angle and largest radius ratio. Exit 1 if a file cannot be read.\n";
    return 2;
  }
  int status = 0;
  for (int f = 1; f < argc; ++f)
  {
    Soup soup;
    if (!Read(argv[f], soup) || soup.points.empty())
    {
      std::cerr << "dciso-check-written-mesh: cannot read '" << argv[f] << "'\n";
      status = 1;
      continue;
    }
    const Measures m = Measure(soup);
    std::cout << std::setprecision(17) << "file " << argv[f] << " points " << soup.points.size() << " distinct_points "
              << m.distinctPoints << " point_type " << soup.pointType << " triangles " << m.triangles << " other_cells "
              << m.otherCells << " facets " << m.facets << " facet_share "
              << (m.triangles ? double(m.facets) / double(m.triangles) : 1.0) << " area " << m.area << " volume "
              << m.volume << " euler " << m.euler << " edge_manifold " << (m.edgeManifold ? 1 : 0) << " oriented "
              << (m.oriented ? 1 : 0) << " self_intersecting " << SelfIntersecting(soup);
    const Shape shape = MeasureShape(soup);
    std::cout << " shortest_edge " << shape.shortestEdge << " longest_edge " << shape.longestEdge << " min_angle_deg "
              << shape.minAngle << " max_angle_deg " << shape.maxAngle << " tetrahedra " << soup.tetrahedra.size()
              << " min_dihedral_deg " << shape.minDihedral << " max_radius_ratio " << shape.maxRadiusRatio << "\n";
  }
  return status;
}
