#ifndef dcisoImplicitShapes_h
#define dcisoImplicitShapes_h

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace dciso
{
using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<std::array<double, 3>, 3>;

/** Rotation R = Rz(gamma) Ry(beta) Rx(alpha), angles in degrees. */
Matrix3 RotationFromEulerAngles(const Vector3 & degrees);

/** \brief A solid defined by f(p) >= 0, p in physical coordinates (mm).
 *
 * f is zero exactly on the analytic boundary and behaves like a signed distance near it (positive
 * inside), so a grey rendering level + scale * f has the boundary as its exact level set. */
class ImplicitShape
{
public:
  virtual ~ImplicitShape() = default;
  virtual double Evaluate(const Vector3 & p) const = 0;
  /** |f(p) - f(q)| <= L |p - q|; infinity when unknown. */
  virtual double LipschitzBound() const = 0;
  virtual std::string Name() const = 0;
  /** Analytic facts of the solid (volume, area, Euler characteristic, medial axis...). */
  virtual void DescribeFacts(nlohmann::json & facts) const = 0;
};

/** Ellipsoid with semi-axes (any order), centre and rotation; a sphere when all are equal.
 * f = (1 - r) * min(semi-axes), with r the ellipsoidal radius. */
std::unique_ptr<ImplicitShape> MakeEllipsoid(const Vector3 & semiAxes,
                                             const Vector3 & center,
                                             const Matrix3 & rotation);

/** Solid torus of major radius R and minor radius r around the rotated z axis; f = r - distance to the core circle. */
std::unique_ptr<ImplicitShape> MakeTorus(double majorRadius,
                                         double minorRadius,
                                         const Vector3 & center,
                                         const Matrix3 & rotation);

/** Genus 2: the union of two tori side by side, centred at +-(R + r/2) on the rotated x axis,
 * whose tubes overlap in one lens. */
std::unique_ptr<ImplicitShape> MakeDoubleTorus(double majorRadius,
                                               double minorRadius,
                                               const Vector3 & center,
                                               const Matrix3 & rotation);

/** Parameters of the bone-like trabecular phantom. */
struct TrabecularParameters
{
  Vector3 center{ 0, 0, 0 };
  /** "ball" or "cylinder" (axis z, height 2 * containerRadius). */
  std::string container{ "cylinder" };
  double containerRadius{ 10.0 };
  /** Period of the gyroid cell, mm (trabecular spacing is about half of it). */
  double period{ 4.0 };
  /** Share of the container that is not bone, in (0, 1). */
  double porosity{ 0.7 };
  /** Amplitude of the smooth seeded noise added to the gyroid field (0 = regular lattice). */
  double noiseAmplitude{ 0.3 };
  std::uint64_t seed{ 1 };
};

/** Plates of a thresholded gyroid sheet |g + noise| < tau inside a ball or cylinder; tau is chosen
 * (on a fixed sampling of the container) so that the porosity is met. */
std::unique_ptr<ImplicitShape> MakeTrabecularBone(const TrabecularParameters & parameters);

/** splitmix64: a counter-based generator, so random fields do not depend on thread order. */
std::uint64_t HashCounter(std::uint64_t seed, std::uint64_t counter);
/** Uniform in [0, 1) from HashCounter. */
double UniformFromCounter(std::uint64_t seed, std::uint64_t counter);
/** Standard normal from two counters (Box-Muller). */
double NormalFromCounter(std::uint64_t seed, std::uint64_t counter);

} // namespace dciso

#endif
