#ifndef dcisoPhantomRendering_h
#define dcisoPhantomRendering_h

#include "dcisoImplicitShapes.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace itk
{
class MultiThreaderBase;
}

namespace dciso
{
/** How a solid becomes voxel values. */
enum class PhantomRendering
{
  /** level + scale * f / (smallest spacing): the level set at `level` is exactly the solid's boundary. */
  Grey,
  /** 1 inside (f >= 0), 0 outside. */
  Binary,
  /** Fraction of the voxel inside the solid (supersampled), times PartialVolumeScale. */
  PartialVolume
};

std::string ToString(PhantomRendering rendering);
/** "grey", "binary" or "partial-volume"; throws std::invalid_argument otherwise. */
PhantomRendering ParsePhantomRendering(const std::string & text);

/** Where the voxels are: index -> physical p = origin + direction * diag(spacing) * index. */
struct PhantomGeometry
{
  std::array<std::size_t, 3> size{ 64, 64, 64 };
  Vector3 spacing{ 1, 1, 1 };
  Vector3 origin{ 0, 0, 0 };
  Matrix3 direction{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };

  Vector3 IndexToPhysical(double i, double j, double k) const;
  /** The physical centre of the voxel grid. */
  Vector3 Center() const;
  /** Physical extent along each index axis, centre to centre. */
  Vector3 Extent() const;
};

struct RenderingParameters
{
  PhantomRendering rendering{ PhantomRendering::Grey };
  double greyLevel{ 100.0 };
  /** Grey units per voxel of distance to the boundary. */
  double greyScale{ 20.0 };
  /** Subsamples per axis for PartialVolume. */
  unsigned supersampling{ 4 };
  double partialVolumeScale{ 1.0 };
  /** Gaussian blur, mm (0: none), then additive Gaussian noise of this standard deviation (0: none). */
  double blurSigma{ 0.0 };
  double noiseSigma{ 0.0 };
  std::uint64_t seed{ 1 };

  /** The level that separates inside from outside in this rendering (inner: value >= level). */
  double Level() const;
};

/** Renders the solid into `values` (size[0] * size[1] * size[2], x fastest), then blurs and adds
 * noise as asked. Deterministic whatever the thread count. */
void RenderShape(const ImplicitShape & shape,
                 const PhantomGeometry & geometry,
                 const RenderingParameters & parameters,
                 double * values,
                 itk::MultiThreaderBase * threader);

/** Uniform noise in [minimum, maximum) per voxel (counter-based, seeded), then blur as asked. */
void RenderNoise(const PhantomGeometry & geometry,
                 double minimum,
                 double maximum,
                 const RenderingParameters & parameters,
                 double * values,
                 itk::MultiThreaderBase * threader);

/** The JSON sidecar: geometry, rendering, level and the shape's analytic facts (shape may be null
 * for noise). */
std::string PhantomSidecarJSON(const std::string & phantomName,
                               const ImplicitShape * shape,
                               const PhantomGeometry & geometry,
                               const RenderingParameters & parameters,
                               const std::string & pixelType);

} // namespace dciso

#endif
