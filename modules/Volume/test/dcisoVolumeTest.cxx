// The inner Delaunay tetrahedra over the shape corpus, all four pairs, and flipped and oblique
// directions: every surface facet has one inner and one outer cell, every tetrahedron is
// positively oriented, and their volumes add up to the volume the surface encloses
// (divergence theorem), to 1e-9.
#include "itkInnerDelaunayTetrahedraFilter.h"

#include "dcisoPhantomCorpus.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace
{
using VolumeFilter = itk::InnerDelaunayTetrahedraFilter<dciso::SurfaceMesh>;

std::vector<CorpusEntry> CorpusWithDirections()
{
  std::vector<CorpusEntry> all = Corpus();
  const double flip[3][3] = { { 1, 0, 0 }, { 0, -1, 0 }, { 0, 0, 1 } };
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double oblique[3][3] = { { c, 0, s }, { 0, 1, 0 }, { -s, 0, c } };
  for (const char * name : { "binary ellipsoid", "bone", "integer ties" })
  {
    const auto & entry =
      *std::find_if(Corpus().begin(), Corpus().end(), [&](const auto & e) { return e.name == name; });
    all.push_back(Reoriented(entry, "y flipped", flip));
    all.push_back(Reoriented(entry, "oblique", oblique));
  }
  return all;
}

/** CGAL's exact orientation of the tetrahedron: a sliver's volume in double can round to 0 or
 * below (integer ties under an origin far from 0). */
CGAL::Orientation ExactOrientation(const dciso::SurfaceMesh * mesh, const itk::IdentifierType * ids)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::array<K::Point_3, 4> p;
  for (int k = 0; k < 4; ++k)
  {
    const auto q = mesh->GetPoint(ids[k]);
    p[k] = K::Point_3(q[0], q[1], q[2]);
  }
  return CGAL::orientation(p[0], p[1], p[2], p[3]);
}

double SignedVolume(const dciso::SurfaceMesh * mesh, const itk::IdentifierType * ids)
{
  const auto p0 = mesh->GetPoint(ids[0]);
  const auto a = mesh->GetPoint(ids[1]) - p0, b = mesh->GetPoint(ids[2]) - p0, d = mesh->GetPoint(ids[3]) - p0;
  return (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
          a[2] * (b[0] * d[1] - b[1] * d[0])) /
         6.0;
}

/** The surface triangles (outward) that are a facet of exactly one of the tetrahedra, with the
 * tetrahedron on their inner side (CGAL's exact orientation): read from the output mesh alone. */
std::size_t SurfaceTrianglesWithOneInnerTetrahedron(const dciso::SurfaceMesh * tetrahedra,
                                                    const std::vector<std::uint32_t> & triangles)
{
  using Facet = std::array<itk::IdentifierType, 3>;
  std::vector<std::pair<Facet, itk::IdentifierType>> facets; // sorted corners, the fourth vertex
  for (auto it = tetrahedra->GetCells()->Begin(); it != tetrahedra->GetCells()->End(); ++it)
  {
    const itk::IdentifierType * v = it.Value()->GetPointIds();
    for (int k = 0; k < 4; ++k)
    {
      Facet f{ v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4] };
      std::sort(f.begin(), f.end());
      facets.push_back({ f, v[k] });
    }
  }
  std::sort(facets.begin(), facets.end());
  std::size_t found = 0;
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    Facet f{ triangles[t], triangles[t + 1], triangles[t + 2] };
    std::sort(f.begin(), f.end());
    const auto first = std::lower_bound(facets.begin(), facets.end(), std::make_pair(f, itk::IdentifierType(0)));
    if (first == facets.end() || first->first != f || (first + 1 != facets.end() && (first + 1)->first == f))
    {
      continue;
    }
    const itk::IdentifierType ids[4]{ triangles[t], triangles[t + 1], triangles[t + 2], first->second };
    found += ExactOrientation(tetrahedra, ids) == CGAL::NEGATIVE ? 1 : 0;
  }
  return found;
}
} // namespace

// Every member compiles (CGAL's habit, the style guide's too).
template class itk::InnerDelaunayTetrahedraFilter<dciso::SurfaceMesh>;

TEST(InnerDelaunayTetrahedra, PartitionTheSolidTheSurfaceEncloses)
{
  for (const auto & entry : CorpusWithDirections())
  {
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      SCOPED_TRACE(entry.name + " pair " + dciso::ToString(pair));
      const Surface surface = Extract(entry, pair, TriangulationMode::Conforming);
      ASSERT_EQ(surface.filter->GetNumberOfNonConformingLoops(), 0u);
      auto volume = VolumeFilter::New();
      volume->SetInput(surface.filter->GetOutput());
      volume->SetDelaunayTriangulation(surface.filter->GetDelaunayTriangulation());
      ASSERT_NO_THROW(volume->Update());
      const auto inner = volume->GetInnerCells();
      // Every surface facet has one inner and one outer cell.
      EXPECT_EQ(inner->separatingFacets, surface.arrays.triangles.size() / 3);
      const auto * tetrahedra = volume->GetOutput();
      ASSERT_EQ(tetrahedra->GetNumberOfCells(), volume->GetNumberOfInnerTetrahedra());
      ASSERT_GT(tetrahedra->GetNumberOfCells(), 0u);
      double sum = 0.0;
      std::size_t negative = 0;
      for (auto it = tetrahedra->GetCells()->Begin(); it != tetrahedra->GetCells()->End(); ++it)
      {
        ASSERT_EQ(it.Value()->GetNumberOfPoints(), 4u);
        negative += ExactOrientation(tetrahedra, it.Value()->GetPointIds()) != CGAL::POSITIVE;
        sum += SignedVolume(tetrahedra, it.Value()->GetPointIds());
      }
      EXPECT_EQ(negative, 0u) << "tetrahedra that are not positively oriented";
      EXPECT_EQ(SurfaceTrianglesWithOneInnerTetrahedron(tetrahedra, surface.arrays.triangles),
                surface.arrays.triangles.size() / 3);
      // The divergence theorem: the enclosed volume of the closed surface.
      EXPECT_NEAR(sum / surface.report.volume, 1.0, 1e-9) << sum << " " << surface.report.volume;
      EXPECT_NEAR(volume->GetVolume() / surface.report.volume, 1.0, 1e-9);
      // The outer cells are the rest: inner and outer make up the whole triangulation.
      EXPECT_EQ(volume->GetNumberOfInnerTetrahedra() + volume->GetNumberOfOuterTetrahedra(),
                surface.filter->GetDelaunayTriangulation()->NumberOfFiniteCells());
    }
  }
}

TEST(InnerDelaunayTetrahedra, WithoutTheirItkCellsGiveTheSameCellsCountsAndVolume)
{
  const auto & entry = *std::find_if(Corpus().begin(), Corpus().end(), [](const auto & e) { return e.name == "bone"; });
  const Surface surface = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Conforming);
  auto run = [&](bool cells)
  {
    auto volume = VolumeFilter::New();
    volume->SetInput(surface.filter->GetOutput());
    volume->SetDelaunayTriangulation(surface.filter->GetDelaunayTriangulation());
    volume->SetBuildTetrahedronCells(cells);
    volume->Update();
    return volume;
  };
  const auto with = run(true), without = run(false);
  ASSERT_GT(with->GetOutput()->GetNumberOfCells(), 0u);
  EXPECT_EQ(without->GetOutput()->GetNumberOfCells(), 0u);
  EXPECT_EQ(without->GetOutput()->GetNumberOfPoints(), surface.filter->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(without->GetNumberOfInnerTetrahedra(), with->GetOutput()->GetNumberOfCells());
  EXPECT_EQ(without->GetNumberOfOuterTetrahedra(), with->GetNumberOfOuterTetrahedra());
  EXPECT_EQ(without->GetVolume(), with->GetVolume());
  EXPECT_EQ(without->GetInnerCells()->cells.vertices, with->GetInnerCells()->cells.vertices);
  // The flat arrays are the output's cells, in order.
  std::size_t c = 0, mismatches = 0;
  for (auto it = with->GetOutput()->GetCells()->Begin(); it != with->GetOutput()->GetCells()->End(); ++it, ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      mismatches += it.Value()->GetPointIds()[k] != without->GetInnerCells()->cells.vertices[4 * c + k] ? 1 : 0;
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(InnerDelaunayTetrahedra, RefuseASurfaceWhoseTrianglesAreNotAllFacetsNamingTheCount)
{
  // Hull mode on a grey ellipsoid under (6,18): about half its triangles are not facets of the
  // triangulation of its points. The flood fill would leak through them: the filter refuses.
  const auto & entry = Corpus().front();
  const Surface hull = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Hull);
  const auto delaunay = dciso::DelaunayTriangulation::Build(hull.arrays.points.data(), hull.arrays.points.size() / 3);
  const auto measured = dciso::MeasureDelaunayConformity(*delaunay, hull.arrays.triangles);
  ASSERT_LT(measured.facets, measured.triangles);
  auto volume = VolumeFilter::New();
  volume->SetInput(hull.filter->GetOutput());
  volume->SetDelaunayTriangulation(delaunay);
  try
  {
    volume->Update();
    FAIL() << "a non-conforming surface was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    const std::string message = e.GetDescription();
    EXPECT_NE(message.find(std::to_string(measured.triangles - measured.facets) + " of the " +
                           std::to_string(measured.triangles) + " surface triangles are not Delaunay facets"),
              std::string::npos)
      << message;
  }
  auto none = VolumeFilter::New();
  none->SetInput(hull.filter->GetOutput());
  EXPECT_THROW(none->Update(), itk::ExceptionObject);
}

TEST(InnerDelaunayTetrahedra, FreeTheTriangulationBeforeBuildingTheTetrahedraWhenAsked)
{
  const auto & entry = Corpus().front();
  const Surface surface = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Conforming);
  for (const bool release : { false, true })
  {
    // A triangulation of our own, so that the filter holds the only other reference.
    auto delaunay = dciso::DelaunayTriangulation::Build(surface.arrays.points.data(), surface.arrays.points.size() / 3);
    const std::weak_ptr<const dciso::DelaunayTriangulation> watch = delaunay;
    auto volume = VolumeFilter::New();
    volume->SetInput(surface.filter->GetOutput());
    volume->SetDelaunayTriangulation(std::move(delaunay));
    volume->SetReleaseDelaunayTriangulation(release);
    volume->Update();
    EXPECT_EQ(watch.expired(), release);
    EXPECT_EQ(volume->GetDelaunayTriangulation() == nullptr, release);
    EXPECT_GT(volume->GetNumberOfInnerTetrahedra(), 0u);
  }
}

TEST(InnerDelaunayTetrahedra, HaveCircumcentresEquidistantFromTheirFourVertices)
{
  // Cells of four nearly coplanar C-vertices (four points of lattice planes, determinant 4e-16 in
  // the grey ellipsoid) put CGAL's double construction several radii off: a centre 2 mm away,
  // "radii" from 0.67 to 0.90 mm. The skeleton's vertices and ball radii are these centres.
  for (const auto & entry : Corpus())
  {
    SCOPED_TRACE(entry.name);
    const Surface surface = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Conforming);
    auto volume = VolumeFilter::New();
    volume->SetInput(surface.filter->GetOutput());
    volume->SetDelaunayTriangulation(surface.filter->GetDelaunayTriangulation());
    volume->Update();
    const dciso::InnerCells & inner = *volume->GetInnerCells();
    const auto & points = surface.arrays.points;
    for (std::size_t c = 0; c < inner.cells.NumberOfCells(); ++c)
    {
      const double * x = &inner.cells.circumcentres[3 * c];
      if (!inner.inner[c])
      {
        ASSERT_TRUE(std::isnan(x[0])) << "only the inner cells' geometry is computed";
        continue;
      }
      double r[4];
      for (int k = 0; k < 4; ++k)
      {
        const double * p = &points[3 * inner.cells.vertices[4 * c + k]];
        r[k] = std::hypot(p[0] - x[0], p[1] - x[1], p[2] - x[2]);
      }
      const double tolerance = 1e-9 * (1 + r[0] + std::abs(x[0]) + std::abs(x[1]) + std::abs(x[2]));
      for (int k = 1; k < 4; ++k)
      {
        ASSERT_NEAR(r[k], r[0], tolerance) << "cell " << c << " corner " << k;
      }
    }
  }
}
