// The cost of one 8-cube, in ns per cube, by configuration class, connectedness pair and mode.
// Rows: PerCube/class:<class>/pair:<k,kbar>/mode:<hull|conforming>.
//
// Each row runs a stream of StreamLength cubes. The corner values are real cubes of the 64^3
// phantoms (ellipsoid and bone), so that the C-vertices have the geometry the extractor meets:
//  - class:histogram-ellipsoid and class:histogram-bone draw cubes from one phantom, empty ones
//    included, so the mix of configurations is that phantom's histogram;
//  - the other classes draw only cubes of their class, from both phantoms: empty, 3-loops (every
//    loop a triangle), geometric (a loop of 4 or more C-vertices: hull tests), tubes (figure 1(d),
//    under (26,6) and (6,26) only) and costliest (the configuration with the largest loop, then the
//    most loops). A class that the phantoms lack gets random values on its configurations; the row's
//    label says which.
// Hull mode is what the extractor does per surface cube (TriangulateCubeOfValues). Conforming mode
// adds the cube's facet programme on a Delaunay triangulation of the stream's C-vertices (the cubes
// laid out on a grid with a gap of one cube), built before the timing; its build cost per cube is
// the counter delaunay_build_ns_per_cube. The sharing of C-vertices between neighbouring cubes, the
// Steiner refinement and the mesh output are not per-cube costs: the Surface rows have them.
#include "dcisoBenchmarkSupport.h"

#include "dcisoConformingTriangulation.h"
#include "dcisoCubeConfigurationTable.h"
#include "dcisoDelaunayTriangulation.h"
#include "dcisoHullCube.h"
#include "dcisoIsoSurfaceExtractor.h"

#include <algorithm>
#include <array>
#include <random>
#include <vector>

namespace dciso::bench
{
namespace
{
/** Cubes per stream: 4096 cubes of 8 doubles (256 kB) stay in the L2 cache, as a slab's do. */
constexpr std::size_t StreamLength = 4096;

using CubeValues = std::array<double, 8>;

enum class CubeClass
{
  HistogramEllipsoid,
  HistogramBone,
  Empty,
  ThreeLoops,
  Geometric,
  Tubes,
  Costliest
};

const char * ClassName(CubeClass c)
{
  switch (c)
  {
    case CubeClass::HistogramEllipsoid:
      return "histogram-ellipsoid";
    case CubeClass::HistogramBone:
      return "histogram-bone";
    case CubeClass::Empty:
      return "empty";
    case CubeClass::ThreeLoops:
      return "3-loops";
    case CubeClass::Geometric:
      return "geometric";
    case CubeClass::Tubes:
      return "tubes";
    case CubeClass::Costliest:
      return "costliest";
  }
  return "";
}

unsigned Configuration(const CubeValues & v)
{
  unsigned c = 0;
  for (unsigned i = 0; i < 8; ++i)
  {
    c |= (v[i] >= Level ? 1u : 0u) << i;
  }
  return c;
}

/** The configuration with the largest loop, then the most loops (the chord programme is cubic in a
 * loop's size). */
unsigned CostliestConfiguration(const CubeConfigurationTable & table)
{
  unsigned best = 0;
  for (unsigned c = 1; c < 256; ++c)
  {
    const auto key = [&](unsigned k) { return std::make_pair(table[k].largestLoop, table[k].numberOfLoops); };
    best = key(c) > key(best) ? c : best;
  }
  return best;
}

bool InClass(unsigned c, CubeClass cls, const CubeConfigurationTable & table)
{
  const CubeConfiguration & conf = table[c];
  switch (cls)
  {
    case CubeClass::HistogramEllipsoid:
    case CubeClass::HistogramBone:
      return true;
    case CubeClass::Empty:
      return conf.numberOfLoops == 0;
    case CubeClass::ThreeLoops:
      return conf.numberOfLoops > 0 && !conf.tube && conf.largestLoop == 3;
    case CubeClass::Geometric:
      return !conf.tube && conf.largestLoop >= 4;
    case CubeClass::Tubes:
      return conf.tube;
    case CubeClass::Costliest:
      return c == CostliestConfiguration(table);
  }
  return false;
}

/** Every 8-cube of a 64^3 phantom. */
const std::vector<CubeValues> & PhantomCubes(Phantom phantom)
{
  static std::vector<CubeValues> cubes[2];
  auto & out = cubes[phantom];
  if (out.empty())
  {
    const unsigned n = 64;
    const float * v = PhantomImage(phantom, n)->GetBufferPointer();
    for (unsigned z = 0; z + 1 < n; ++z)
      for (unsigned y = 0; y + 1 < n; ++y)
        for (unsigned x = 0; x + 1 < n; ++x)
        {
          CubeValues c;
          for (unsigned i = 0; i < 8; ++i)
          {
            c[i] = v[(x + (i & 1u)) + n * ((y + ((i >> 1) & 1u)) + n * (z + ((i >> 2) & 1u)))];
          }
          out.push_back(c);
        }
  }
  return out;
}

/** StreamLength cubes of the class, and whether they are real phantom cubes. */
std::pair<std::vector<CubeValues>, bool> Stream(CubeClass cls, const CubeConfigurationTable & table)
{
  std::vector<CubeValues> pool;
  for (const Phantom p : { Ellipsoid, Bone })
  {
    if ((cls == CubeClass::HistogramEllipsoid && p != Ellipsoid) || (cls == CubeClass::HistogramBone && p != Bone))
    {
      continue;
    }
    for (const CubeValues & c : PhantomCubes(p))
    {
      if (InClass(Configuration(c), cls, table))
      {
        pool.push_back(c);
      }
    }
  }
  std::mt19937_64 random(42);
  std::vector<CubeValues> stream(StreamLength);
  const bool real = !pool.empty();
  if (real)
  {
    std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
    for (auto & c : stream)
    {
      c = pool[pick(random)];
    }
    return { stream, true };
  }
  std::vector<unsigned> configurations;
  for (unsigned c = 0; c < 256; ++c)
  {
    if (InClass(c, cls, table))
    {
      configurations.push_back(c);
    }
  }
  std::uniform_int_distribution<std::size_t> pick(0, configurations.size() - 1);
  std::uniform_real_distribution<double> magnitude(1.0, 100.0);
  for (auto & c : stream)
  {
    const unsigned k = configurations[pick(random)];
    for (unsigned i = 0; i < 8; ++i)
    {
      c[i] = Level + (((k >> i) & 1u) ? magnitude(random) : -magnitude(random));
    }
  }
  return { stream, false };
}

/** The stream's C-vertices, cube k at 2 * (k % 16, k / 16 % 16, k / 256), and their ids by cube
 * edge (12 per cube). */
void LayOut(const std::vector<CubeValues> & stream,
            const CubeConfigurationTable & table,
            std::vector<double> & points,
            std::vector<std::array<std::uint32_t, 12>> & ids)
{
  ids.assign(stream.size(), {});
  for (std::size_t k = 0; k < stream.size(); ++k)
  {
    HullCube cube;
    TriangulateCubeOfValues(stream[k], Level, table, cube);
    const CubeConfiguration & conf = table[cube.configuration];
    const double origin[3] = { 2.0 * double(k % 16), 2.0 * double(k / 16 % 16), 2.0 * double(k / 256) };
    for (int l = 0; l < conf.numberOfLoops; ++l)
    {
      for (int i = 0; i < conf.loops[l].size; ++i)
      {
        const int e = conf.loops[l].edges[i];
        ids[k][e] = static_cast<std::uint32_t>(points.size() / 3);
        for (int a = 0; a < 3; ++a)
        {
          points.push_back(origin[a] + cube.edgePoints[e][a]);
        }
      }
    }
  }
}

void BM_PerCube(benchmark::State & state, CubeClass cls, ConnectednessPair pair, TriangulationMode mode)
{
  const CubeConfigurationTable & table = CubeConfigurationTable::Get(pair);
  const auto [stream, real] = Stream(cls, table);
  std::shared_ptr<DelaunayTriangulation> delaunay;
  std::vector<std::array<std::uint32_t, 12>> ids;
  double buildSeconds = 0;
  if (mode == TriangulationMode::Conforming)
  {
    std::vector<double> points;
    LayOut(stream, table, points, ids);
    const auto start = std::chrono::steady_clock::now();
    const std::array<double, 3> extent{ 1.0, 1.0, 1.0 };
    if (points.size() >= 12)
    {
      delaunay = DelaunayTriangulation::Build(points.data(), points.size() / 3, true, 1, extent.data());
    }
    buildSeconds = SecondsSince(start);
  }
  std::size_t triangles = 0, conforming = 0;
  HullCube cube;
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    triangles = conforming = 0;
    for (std::size_t k = 0; k < stream.size(); ++k)
    {
      TriangulateCubeOfValues(stream[k], Level, table, cube);
      triangles += std::size_t(cube.outcome.numberOfTriangles);
      const CubeConfiguration & conf = table[cube.configuration];
      if (delaunay && (conf.tube || conf.largestLoop >= 4))
      {
        std::array<std::uint32_t, 36> vertexTriangles;
        for (int t = 0; t < cube.outcome.numberOfTriangles; ++t)
        {
          for (int v = 0; v < 3; ++v)
          {
            vertexTriangles[std::size_t(3 * t + v)] = ids[k][cube.triangles[std::size_t(t)][std::size_t(v)]];
          }
        }
        conforming += std::size_t(
          RetriangulateCubeOnDelaunay(cube.configuration, table, ids[k].data(), *delaunay, vertexTriangles.data())
            .conformingLoops);
      }
      benchmark::DoNotOptimize(cube.triangles.data());
    }
  }
  const double cubes = double(state.iterations()) * double(stream.size());
  state.counters["ns_per_cube"] = SecondsSince(loopStart) * 1e9 / cubes;
  state.counters["triangles_per_cube"] = double(triangles) / double(stream.size());
  state.SetItemsProcessed(static_cast<int64_t>(cubes));
  if (mode == TriangulationMode::Conforming)
  {
    state.counters["delaunay_build_ns_per_cube"] = buildSeconds * 1e9 / double(stream.size());
    state.counters["conforming_loops_per_cube"] = double(conforming) / double(stream.size());
  }
  state.SetLabel(real ? "real phantom cubes" : "random values (no such cube in the phantoms)");
}
} // namespace

void RegisterPerCubeBenchmarks()
{
  const CubeClass classes[] = { CubeClass::HistogramEllipsoid, CubeClass::HistogramBone, CubeClass::Empty,
                                CubeClass::ThreeLoops,         CubeClass::Geometric,     CubeClass::Tubes,
                                CubeClass::Costliest };
  for (const CubeClass cls : classes)
  {
    for (const ConnectednessPair pair : AllConnectednessPairs)
    {
      if (cls == CubeClass::Tubes && !(pair == ConnectednessPair::Pair26_6 || pair == ConnectednessPair::Pair6_26))
      {
        continue;
      }
      for (const TriangulationMode mode : { TriangulationMode::Hull, TriangulationMode::Conforming })
      {
        const std::string name = std::string("PerCube/class:") + ClassName(cls) + "/pair:" + ToString(pair) +
                                 "/mode:" + (mode == TriangulationMode::Hull ? "hull" : "conforming");
        benchmark::RegisterBenchmark(name.c_str(), BM_PerCube, cls, pair, mode)->Unit(benchmark::kMicrosecond);
      }
    }
  }
}

} // namespace dciso::bench
