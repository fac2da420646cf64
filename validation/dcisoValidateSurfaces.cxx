// The surface validation: every case of dcisoValidationCases (ellipsoids grey, binary and partial
// volume, anisotropic, rotated under three direction matrices, spheroids, tori, bone phantoms,
// noise, a label map) through the toolkit (hull and conforming mode, all four connectedness
// pairs) and its peers (vtkMarchingCubes, vtkFlyingEdges3D, itk::BinaryMask3DMeshSource on binary
// inputs), measured the same way for all: manifoldness, the Euler characteristic against the
// digital-topology formula of the pair, the share of triangles that are facets of a fresh
// Delaunay triangulation of the surface's points (CGAL's exact predicates), the area and volume
// errors and the distance of the vertices to the analytic boundary, and the triangles' smallest
// angles. Prints Markdown (docs/validation/REPORT.md is its output), writes CSV with --csv.
#include "dcisoDelaunayTriangulation.h"
#include "dcisoDigitalTopology.h"
#include "dcisoSurfaceMeshAnalysis.h"
#include "dcisoValidationCases.h"
#include "dcisoValidationPeers.h"
#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace dciso;
using namespace dciso::validation;

/** Degrees per bin of the smallest-angle histogram (the smallest angle of a triangle is at most
 * 60 degrees: 12 bins). */
constexpr double AngleBin = 5.0;
constexpr int AngleBins = 12;

struct Method
{
  std::string name; // "ours" or the peer's name
  std::string mode; // hull, conforming or "-"
  std::string pair; // the connectedness pair, or "-"
};

struct Measures
{
  Method method;
  SurfaceMeshReport report;
  DelaunayConformity conformity;
  bool knownExpectedEuler{ false };
  long long expectedEuler{ 0 };
  double areaError{ NAN }, volumeError{ NAN }, maxDistance{ NAN }, meanDistance{ NAN };
  double smallestAngle{ 0 }, meanSmallestAngle{ 0 };
  std::array<std::size_t, AngleBins> angles{};
};

double SmallestAngle(const double * a, const double * b, const double * c)
{
  const double * p[3] = { a, b, c };
  double smallest = 180;
  for (int k = 0; k < 3; ++k)
  {
    const double * x = p[k];
    const double * y = p[(k + 1) % 3];
    const double * z = p[(k + 2) % 3];
    const double u[3] = { y[0] - x[0], y[1] - x[1], y[2] - x[2] }, w[3] = { z[0] - x[0], z[1] - x[1], z[2] - x[2] };
    const double cross[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    const double angle = std::atan2(std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]),
                                    u[0] * w[0] + u[1] * w[1] + u[2] * w[2]);
    smallest = std::min(smallest, angle * 180 / M_PI);
  }
  return smallest;
}

Measures Measure(const ValidationCase & c,
                 Method method,
                 const std::vector<double> & points,
                 const std::vector<std::uint32_t> & triangles)
{
  Measures m;
  m.method = std::move(method);
  m.report = AnalyzeSurfaceMesh(points, triangles);
  m.conformity = MeasureDelaunayConformity(points, triangles);
  if (c.area > 0)
  {
    m.areaError = (m.report.area - c.area) / c.area;
    m.volumeError = (std::abs(m.report.volume) - c.volume) / c.volume;
  }
  if (c.distance)
  {
    double sum = 0, largest = 0;
    for (std::size_t v = 0; v < points.size() / 3; ++v)
    {
      const double d = c.distance({ points[3 * v], points[3 * v + 1], points[3 * v + 2] });
      sum += d;
      largest = std::max(largest, d);
    }
    m.maxDistance = largest;
    m.meanDistance = points.empty() ? 0 : sum / double(points.size() / 3);
  }
  double smallest = 60, sum = 0;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const double a =
      SmallestAngle(&points[3 * triangles[t]], &points[3 * triangles[t + 1]], &points[3 * triangles[t + 2]]);
    smallest = std::min(smallest, a);
    sum += a;
    ++m.angles[std::min(AngleBins - 1, static_cast<int>(a / AngleBin))];
  }
  m.smallestAngle = smallest;
  m.meanSmallestAngle = triangles.empty() ? 0 : sum / double(triangles.size() / 3);
  return m;
}

/** The inner voxels of a case, x fastest. */
std::vector<std::uint8_t> InnerVoxels(const ValidationCase & c)
{
  const std::size_t n = c.image->GetBufferedRegion().GetNumberOfPixels();
  std::vector<std::uint8_t> inner(n);
  const float * v = c.image->GetBufferPointer();
  for (std::size_t i = 0; i < n; ++i)
  {
    inner[i] = c.byLabel ? v[i] == float(c.level) : v[i] >= float(c.level);
  }
  return inner;
}

std::vector<Measures> RunCase(const ValidationCase & c)
{
  std::vector<Measures> out;
  const auto region = c.image->GetLargestPossibleRegion().GetSize();
  const std::array<std::size_t, 3> size{ region[0], region[1], region[2] };
  const std::vector<std::uint8_t> inner = InnerVoxels(c);
  for (const auto mode : { TriangulationMode::Hull, TriangulationMode::Conforming })
  {
    for (const auto pair : AllConnectednessPairs)
    {
      auto filter = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
      filter->SetInput(c.image);
      filter->SetLevel(c.level);
      filter->SetSelectLabel(c.byLabel);
      filter->SetLabel(c.level);
      filter->SetConnectednessPair(pair);
      filter->SetTriangulationMode(mode);
      filter->Update();
      const MeshArrays arrays = ToArrays(filter->GetOutput());
      Measures m = Measure(c,
                           { "ours", mode == TriangulationMode::Hull ? "hull" : "conforming", ToString(pair) },
                           arrays.points,
                           arrays.triangles);
      m.knownExpectedEuler = true;
      m.expectedEuler = 2 * DigitalEulerCharacteristic(inner, size, pair);
      out.push_back(m);
    }
  }
  // The peers see the inner voxels as 1 and the others as 0 for a label; the grey values otherwise.
  std::vector<float> values(inner.size());
  const double level = c.byLabel ? 0.5 : c.level;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    values[i] = c.byLabel ? float(inner[i]) : c.image->GetBufferPointer()[i];
  }
  std::vector<Peer> peers{ Peer::MarchingCubes, Peer::FlyingEdges };
  if (c.binary || c.byLabel)
  {
    peers.push_back(Peer::BinaryMask3DMeshSource);
  }
  for (const Peer peer : peers)
  {
    const PeerSurface s = ExtractPeerSurface(peer, values.data(), size, level, GeometryOf(c.image));
    Measures m = Measure(c, { ToString(peer), "-", "-" }, s.points, s.triangles);
    m.knownExpectedEuler = c.knownEuler;
    m.expectedEuler = c.surfaceEuler;
    out.push_back(m);
  }
  return out;
}

std::string Format(double value, const char * format)
{
  if (std::isnan(value))
  {
    return "-";
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

/** What --check asks of the toolkit: a closed oriented manifold with the digital Euler
 * characteristic in both modes, and every triangle a Delaunay facet in conforming mode. */
std::string CheckFailure(const Measures & m)
{
  if (m.method.name != "ours")
  {
    return {};
  }
  std::string failure;
  if (!m.report.IsClosedOrientedManifold())
  {
    failure += " not a closed oriented manifold (" + m.report.Summary() + ");";
  }
  if (m.report.eulerCharacteristic != m.expectedEuler)
  {
    failure +=
      " chi " + std::to_string(m.report.eulerCharacteristic) + ", digital " + std::to_string(m.expectedEuler) + ";";
  }
  if (m.method.mode == "conforming" && m.conformity.facets != m.conformity.triangles)
  {
    failure += " " + std::to_string(m.conformity.triangles - m.conformity.facets) + " triangles are not facets;";
  }
  return failure;
}

void PrintTable(const ValidationCase & c, const std::vector<Measures> & rows)
{
  const double h = *std::max_element(c.image->GetSpacing().Begin(), c.image->GetSpacing().End());
  std::cout << "\n### " << c.name << "\n\n";
  std::cout << "Level " << c.level << (c.byLabel ? " (label)" : "") << ", voxels "
            << c.image->GetLargestPossibleRegion().GetSize() << ", largest spacing " << h << " mm";
  if (c.area > 0)
  {
    std::cout << "; analytic area " << Format(c.area, "%.4f") << " mm^2, volume " << Format(c.volume, "%.4f")
              << " mm^3";
  }
  std::cout << ". Distances in voxels of the largest spacing.\n\n";
  std::cout << "| method | mode | pair | vertices | triangles | closed oriented manifold | chi (expected) | Delaunay "
               "facets | area error | volume error | distance max | distance mean | smallest angle | mean smallest "
               "angle |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Measures & m : rows)
  {
    std::cout << "| " << m.method.name << " | " << m.method.mode << " | " << m.method.pair << " | "
              << m.report.numberOfReferencedPoints << " | " << m.report.numberOfTriangles << " | "
              << (m.report.IsClosedOrientedManifold() ? "yes" : "**no**: " + m.report.Summary()) << " | "
              << m.report.eulerCharacteristic
              << (m.knownExpectedEuler ? (m.report.eulerCharacteristic == m.expectedEuler ? " (" : " (**") +
                                           std::to_string(m.expectedEuler) +
                                           (m.report.eulerCharacteristic == m.expectedEuler ? ")" : "**)")
                                       : std::string())
              << " | " << Format(100.0 * m.conformity.FacetShare(), "%.2f %%") << " | "
              << Format(100.0 * m.areaError, "%+.3f %%") << " | " << Format(100.0 * m.volumeError, "%+.3f %%") << " | "
              << Format(m.maxDistance / h, "%.3f") << " | " << Format(m.meanDistance / h, "%.4f") << " | "
              << Format(m.smallestAngle, "%.2f") << " | " << Format(m.meanSmallestAngle, "%.1f") << " |\n";
  }
}

void WriteCsvHeader(std::ostream & csv)
{
  csv << "case,family,resolution,largest_spacing_mm,method,mode,pair,vertices,triangles,closed_oriented_manifold,"
         "euler,expected_euler,facets,facet_share,area_error,volume_error,max_distance_mm,mean_distance_mm,"
         "smallest_angle,mean_smallest_angle";
  for (int b = 0; b < AngleBins; ++b)
  {
    csv << ",angles_" << int(b * AngleBin) << "_" << int((b + 1) * AngleBin);
  }
  csv << "\n";
}

void WriteCsvRows(std::ostream & csv, const ValidationCase & c, const std::vector<Measures> & rows)
{
  const double h = *std::max_element(c.image->GetSpacing().Begin(), c.image->GetSpacing().End());
  for (const Measures & m : rows)
  {
    csv << '"' << c.name << "\"," << c.family << ',' << c.resolution << ',' << h << ',' << m.method.name << ','
        << m.method.mode << ",\"" << m.method.pair << "\"," << m.report.numberOfReferencedPoints << ','
        << m.report.numberOfTriangles << ',' << m.report.IsClosedOrientedManifold() << ','
        << m.report.eulerCharacteristic << ',' << (m.knownExpectedEuler ? std::to_string(m.expectedEuler) : "") << ','
        << m.conformity.facets << ',' << m.conformity.FacetShare() << ',' << m.areaError << ',' << m.volumeError << ','
        << m.maxDistance << ',' << m.meanDistance << ',' << m.smallestAngle << ',' << m.meanSmallestAngle;
    for (const std::size_t n : m.angles)
    {
      csv << ',' << n;
    }
    csv << "\n";
  }
}

/** One line on stderr, redrawn: a bar of the cases done, the count and the case's name. */
void ShowProgress(std::size_t done, std::size_t total, const std::string & name)
{
  constexpr int Width = 30;
  const int filled = total ? int(Width * done / total) : Width;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(Width - filled, '.') << "] " << done << "/" << total
            << " " << name << "\033[K" << std::flush;
}

/** The cases whose name contains one of the comma-separated `filters` (all if empty); throws if a
 * filter matches no case. */
std::vector<ValidationCase> SelectCases(std::vector<ValidationCase> cases, const std::string & filters)
{
  if (filters.empty())
  {
    return cases;
  }
  std::vector<std::string> wanted;
  std::stringstream in(filters);
  for (std::string item; std::getline(in, item, ',');)
  {
    wanted.push_back(item);
  }
  std::vector<ValidationCase> out;
  for (const std::string & w : wanted)
  {
    bool found = false;
    for (const ValidationCase & c : cases)
    {
      if (c.name.find(w) != std::string::npos)
      {
        found = true;
        if (std::none_of(out.begin(), out.end(), [&](const ValidationCase & o) { return o.name == c.name; }))
        {
          out.push_back(c);
        }
      }
    }
    if (!found)
    {
      throw std::invalid_argument("no case named like '" + w +
                                  "' (the cases: grey ellipsoid, binary ellipsoid, "
                                  "partial-volume ellipsoid, prolate spheroid, oblate spheroid, torus, double torus, "
                                  "label map, bone, uniform noise)");
    }
  }
  return out;
}

std::vector<unsigned> ParseResolutions(const std::string & text)
{
  std::vector<unsigned> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
  {
    const int n = std::atoi(item.c_str());
    if (n < 8 || n > 1024)
    {
      throw std::invalid_argument("resolutions are voxels across, 8 to 1024: '" + item + "'");
    }
    out.push_back(unsigned(n));
  }
  return out;
}
} // namespace

int main(int argc, char * argv[])
{
  std::vector<unsigned> resolutions{ 24, 48, 96 };
  std::string csvPath, caseFilter;
  bool check = false;
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      if (std::strcmp(argv[i], "--resolutions") == 0 && i + 1 < argc)
        resolutions = ParseResolutions(argv[++i]);
      else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc)
        csvPath = argv[++i];
      else if (std::strcmp(argv[i], "--check") == 0)
        check = true;
      else if (std::strcmp(argv[i], "--cases") == 0 && i + 1 < argc)
        caseFilter = argv[++i];
      else
      {
        std::cerr << "usage: dciso-validate-surfaces [--resolutions N,N,...] [--cases NAME,NAME,...] [--csv FILE] "
                     "[--check]\n";
        return 2;
      }
    }
  }
  catch (const std::exception & e)
  {
    std::cerr << "dciso-validate-surfaces: " << e.what() << "\n";
    return 2;
  }
  vtkSMPTools::Initialize(1);
  std::ofstream csv;
  if (!csvPath.empty())
  {
    csv.open(csvPath);
    if (!csv)
    {
      std::cerr << "dciso-validate-surfaces: cannot write '" << csvPath << "'\n";
      return 1;
    }
    WriteCsvHeader(csv);
  }
  std::vector<ValidationCase> cases;
  try
  {
    cases = SelectCases(MakeValidationCases(resolutions), caseFilter);
  }
  catch (const std::exception & e)
  {
    std::cerr << "dciso-validate-surfaces: " << e.what() << "\n";
    return 2;
  }
  std::cout << "## The surface tables\n";
  int failures = 0;
  for (std::size_t k = 0; k < cases.size(); ++k)
  {
    ShowProgress(k, cases.size(), cases[k].name);
    const std::vector<Measures> rows = RunCase(cases[k]);
    PrintTable(cases[k], rows);
    if (csv.is_open())
    {
      WriteCsvRows(csv, cases[k], rows);
    }
    for (const Measures & m : rows)
    {
      const std::string failure = CheckFailure(m);
      if (!failure.empty())
      {
        ++failures;
        std::cerr << "\n" << cases[k].name << ", " << m.method.mode << " " << m.method.pair << ":" << failure << "\n";
      }
    }
  }
  ShowProgress(cases.size(), cases.size(), "done");
  std::cerr << "\n";
  if (failures > 0)
  {
    std::cerr << failures << " surfaces of the toolkit failed the checks\n";
  }
  return check && failures > 0 ? 1 : 0;
}
