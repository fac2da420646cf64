#ifndef dcisoBenchmarkSupport_h
#define dcisoBenchmarkSupport_h

// What the benchmark files share: the phantoms (rendered once per size), the counters, and the
// registration of each file's benchmarks.
#include <itkImage.h>
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

namespace dciso::bench
{
using ImageType = itk::Image<float, 3>;

/** The level of every benchmark: the phantoms are 0 outside, 200 inside. */
constexpr double Level = 100.0;

enum Phantom
{
  Ellipsoid = 0,
  Bone = 1,
  /** The ellipsoid moved off the grid's centre by (0.3, -0.2, 0.15) voxel: the centred one is
   * mirror-symmetric, with many exactly cospherical points, which makes its skeleton smaller. */
  OffCentreEllipsoid = 2
};

/** "ellipsoid", "bone" or "ellipsoid-off-centre". */
std::string PhantomName(Phantom phantom);

/** A grey ellipsoid (semi-axes 0.45, 0.35, 0.25 n; centred, or not) or the noisy, blurred bone
 * phantom (porosity 0.7, period n / 8) on an n^3 grid, rendered once per run. */
const ImageType * PhantomImage(Phantom phantom, unsigned n);

/** The same voxels for VTK, sharing the buffer. */
vtkSmartPointer<vtkImageData> AsVtk(const ImageType * image);

/** Hands the memory freed by earlier benchmarks back to the system, so that the next one starts
 * from fresh pages, as a new `dciso` process does. Without it, whichever of the conforming mode and
 * its peer ran second reused the pages of the first one's triangulation (2 GB on bone 256^3), and
 * on this machine that alone moved the one-thread ratio between 1.16 and 1.37. */
void StartFromFreshPages();

/** Before each timed iteration, with the timer paused: StartFromFreshPages, so that every
 * iteration pays for its memory as a new process does. Without it the peers that recycle their
 * heap between iterations (VTK's filters) paid for fresh pages once, ours on every iteration
 * (their output arrays are mapped afresh): flying edges on the bone phantom at 256^3 took 304 to
 * 1175 ms depending on what ran before it. Returns the iteration's start. */
std::chrono::steady_clock::time_point StartIterationOnFreshPages(benchmark::State & state);

inline double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/** The process's peak resident memory so far, in MB (getrusage). */
double PeakResidentMegabytes();

/** Counters of a surface benchmark whose timed loop took `loopSeconds` in all: voxels per second
 * (items_per_second), triangles per second, ns_per_cube (per 8-cube of the grid) and Complexity(oN)
 * over the voxels. `loopSeconds` is the sum of the iterations' times. ns_per_cube is a plain number of nanoseconds: as
 * an inverted rate Google Benchmark printed 4.66 ns as "4.66s". */
void SetSurfaceCounters(benchmark::State & state, const ImageType * image, double triangles, double loopSeconds);

/** Each file's benchmarks, registered from main. */
void RegisterPerCubeBenchmarks();
void RegisterSurfaceBenchmarks();
void RegisterPipelineBenchmarks();
void RegisterAnisotropicBenchmarks();

} // namespace dciso::bench

#endif
