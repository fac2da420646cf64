#include "dcisoImplicitShapes.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace dciso
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

Vector3 ToLocal(const Vector3 & p, const Vector3 & center, const Matrix3 & r)
{
  const Vector3 d{ p[0] - center[0], p[1] - center[1], p[2] - center[2] };
  // R^T d
  return { r[0][0] * d[0] + r[1][0] * d[1] + r[2][0] * d[2],
           r[0][1] * d[0] + r[1][1] * d[1] + r[2][1] * d[2],
           r[0][2] * d[0] + r[1][2] * d[1] + r[2][2] * d[2] };
}

Vector3 Column(const Matrix3 & r, int j)
{
  return { r[0][j], r[1][j], r[2][j] };
}

nlohmann::json ToJson(const Matrix3 & m)
{
  return nlohmann::json::array(
    { { m[0][0], m[0][1], m[0][2] }, { m[1][0], m[1][1], m[1][2] }, { m[2][0], m[2][1], m[2][2] } });
}

/** Exact surface area of an ellipsoid with a >= b >= c (Legendre's elliptic-integral form). */
double EllipsoidSurfaceArea(double a, double b, double c)
{
  if (a - c <= 1e-12 * a)
  {
    return 4.0 * Pi * a * a;
  }
  if (a - b <= 1e-12 * a)
  {
    // Oblate spheroid a = b > c.
    const double e = std::sqrt(1.0 - (c * c) / (a * a));
    return 2.0 * Pi * a * a * (1.0 + (1.0 - e * e) / e * std::atanh(e));
  }
  if (b - c <= 1e-12 * a)
  {
    // Prolate spheroid a > b = c.
    const double e = std::sqrt(1.0 - (b * b) / (a * a));
    return 2.0 * Pi * b * b * (1.0 + a / (b * e) * std::asin(e));
  }
  const double phi = std::acos(c / a);
  const double k = std::sqrt((a * a * (b * b - c * c)) / (b * b * (a * a - c * c)));
  const double s = std::sin(phi);
  return 2.0 * Pi * c * c +
         2.0 * Pi * a * b / s * (std::ellint_2(k, phi) * s * s + std::ellint_1(k, phi) * std::cos(phi) * std::cos(phi));
}

class Ellipsoid final : public ImplicitShape
{
public:
  Ellipsoid(const Vector3 & semiAxes, const Vector3 & center, const Matrix3 & rotation)
    : m_Axes(semiAxes)
    , m_Center(center)
    , m_Rotation(rotation)
    , m_Scale(std::min({ semiAxes[0], semiAxes[1], semiAxes[2] }))
  {
    for (double a : semiAxes)
    {
      if (!(a > 0) || !std::isfinite(a))
      {
        throw std::invalid_argument("ellipsoid semi-axes must be positive");
      }
    }
  }
  double Evaluate(const Vector3 & p) const override
  {
    const Vector3 q = ToLocal(p, m_Center, m_Rotation);
    const double r = std::sqrt((q[0] / m_Axes[0]) * (q[0] / m_Axes[0]) + (q[1] / m_Axes[1]) * (q[1] / m_Axes[1]) +
                               (q[2] / m_Axes[2]) * (q[2] / m_Axes[2]));
    return (1.0 - r) * m_Scale;
  }
  double LipschitzBound() const override { return 1.0; }
  std::string Name() const override
  {
    const bool sphere = m_Axes[0] == m_Axes[1] && m_Axes[1] == m_Axes[2];
    return sphere ? "sphere" : "ellipsoid";
  }
  void DescribeFacts(nlohmann::json & facts) const override
  {
    // Sort the semi-axes, keeping their directions.
    std::array<int, 3> order{ 0, 1, 2 };
    std::sort(order.begin(), order.end(), [&](int i, int j) { return m_Axes[i] > m_Axes[j]; });
    const double a = m_Axes[order[0]], b = m_Axes[order[1]], c = m_Axes[order[2]];
    facts["semi_axes"] = m_Axes;
    facts["center"] = m_Center;
    facts["rotation"] = ToJson(m_Rotation);
    facts["volume"] = 4.0 / 3.0 * Pi * a * b * c;
    facts["surface_area"] = EllipsoidSurfaceArea(a, b, c);
    facts["euler_characteristic_object"] = 1;
    facts["euler_characteristic_surface"] = 2;
    facts["genus"] = 0;
    nlohmann::json medial;
    const double tolerance = 1e-12 * a;
    if (a - c <= tolerance)
    {
      medial["type"] = "point";
      medial["center"] = m_Center;
      medial["radius"] = a;
    }
    else if (b - c <= tolerance)
    {
      medial["type"] = "segment";
      medial["center"] = m_Center;
      medial["direction"] = Column(m_Rotation, order[0]);
      medial["half_length"] = (a * a - b * b) / a;
      medial["radius_function"] = "r^2 = b^2 (1 - x^2 / (a^2 - b^2)), x along direction";
    }
    else if (a - b <= tolerance)
    {
      medial["type"] = "disc";
      medial["center"] = m_Center;
      medial["normal"] = Column(m_Rotation, order[2]);
      medial["radius"] = (a * a - c * c) / a;
      medial["radius_function"] = "r^2 = c^2 (1 - rho^2 / (a^2 - c^2))";
    }
    else
    {
      medial["type"] = "elliptic_disc";
      medial["center"] = m_Center;
      medial["directions"] = { Column(m_Rotation, order[0]), Column(m_Rotation, order[1]) };
      medial["normal"] = Column(m_Rotation, order[2]);
      medial["semi_axes"] = { (a * a - c * c) / a, (b * b - c * c) / b };
      medial["radius_function"] = "r^2 = c^2 (1 - x^2 / (a^2 - c^2) - y^2 / (b^2 - c^2))";
    }
    medial["sorted_semi_axes"] = { a, b, c };
    facts["medial_axis"] = medial;
  }

private:
  Vector3 m_Axes, m_Center;
  Matrix3 m_Rotation;
  double m_Scale;
};

void CheckTorusRadii(double major, double minor)
{
  if (!(minor > 0) || !(major > minor) || !std::isfinite(major))
  {
    throw std::invalid_argument("torus radii must satisfy R > r > 0");
  }
}

double TorusField(const Vector3 & q, double major, double minor)
{
  const double rho = std::hypot(q[0], q[1]) - major;
  return minor - std::hypot(rho, q[2]);
}

class Torus final : public ImplicitShape
{
public:
  Torus(double major, double minor, const Vector3 & center, const Matrix3 & rotation)
    : m_Major(major)
    , m_Minor(minor)
    , m_Center(center)
    , m_Rotation(rotation)
  {
    CheckTorusRadii(major, minor);
  }
  double Evaluate(const Vector3 & p) const override
  {
    return TorusField(ToLocal(p, m_Center, m_Rotation), m_Major, m_Minor);
  }
  double LipschitzBound() const override { return 1.0; }
  std::string Name() const override { return "torus"; }
  void DescribeFacts(nlohmann::json & facts) const override
  {
    facts["major_radius"] = m_Major;
    facts["minor_radius"] = m_Minor;
    facts["center"] = m_Center;
    facts["rotation"] = ToJson(m_Rotation);
    facts["volume"] = 2.0 * Pi * Pi * m_Major * m_Minor * m_Minor;
    facts["surface_area"] = 4.0 * Pi * Pi * m_Major * m_Minor;
    facts["euler_characteristic_object"] = 0;
    facts["euler_characteristic_surface"] = 0;
    facts["genus"] = 1;
    facts["medial_axis"] = { { "type", "circle" },
                             { "center", m_Center },
                             { "normal", Column(m_Rotation, 2) },
                             { "radius", m_Major },
                             { "ball_radius", m_Minor } };
  }

private:
  double m_Major, m_Minor;
  Vector3 m_Center;
  Matrix3 m_Rotation;
};

class DoubleTorus final : public ImplicitShape
{
public:
  DoubleTorus(double major, double minor, const Vector3 & center, const Matrix3 & rotation)
    : m_Major(major)
    , m_Minor(minor)
    , m_Offset(major + 0.5 * minor)
    , m_Center(center)
    , m_Rotation(rotation)
  {
    CheckTorusRadii(major, minor);
  }
  double Evaluate(const Vector3 & p) const override
  {
    const Vector3 q = ToLocal(p, m_Center, m_Rotation);
    const double left = TorusField({ q[0] + m_Offset, q[1], q[2] }, m_Major, m_Minor);
    const double right = TorusField({ q[0] - m_Offset, q[1], q[2] }, m_Major, m_Minor);
    return std::max(left, right);
  }
  double LipschitzBound() const override { return 1.0; }
  std::string Name() const override { return "double-torus"; }
  void DescribeFacts(nlohmann::json & facts) const override
  {
    facts["major_radius"] = m_Major;
    facts["minor_radius"] = m_Minor;
    facts["torus_centers_offset"] = m_Offset;
    facts["center"] = m_Center;
    facts["rotation"] = ToJson(m_Rotation);
    facts["euler_characteristic_object"] = -1;
    facts["euler_characteristic_surface"] = -2;
    facts["genus"] = 2;
    facts["volume"] = nullptr; // the union has no closed form (the tubes overlap in a lens)
  }

private:
  double m_Major, m_Minor, m_Offset;
  Vector3 m_Center;
  Matrix3 m_Rotation;
};

class TrabecularBone final : public ImplicitShape
{
public:
  explicit TrabecularBone(const TrabecularParameters & p)
    : m_P(p)
    , m_Frequency(2.0 * Pi / p.period)
  {
    if (!(p.porosity > 0 && p.porosity < 1))
    {
      throw std::invalid_argument("porosity must lie in (0, 1)");
    }
    if (!(p.containerRadius > 0) || !(p.period > 0))
    {
      throw std::invalid_argument("container radius and period must be positive");
    }
    if (p.container != "ball" && p.container != "cylinder")
    {
      throw std::invalid_argument("container must be 'ball' or 'cylinder', not '" + p.container + "'");
    }
    // Smooth seeded noise: 8 plane waves at half the gyroid frequency.
    for (int i = 0; i < 8; ++i)
    {
      const double u = 2.0 * UniformFromCounter(p.seed, 3 * i) - 1.0;
      const double phi = 2.0 * Pi * UniformFromCounter(p.seed, 3 * i + 1);
      const double s = std::sqrt(1.0 - u * u);
      const double k = 0.5 * m_Frequency;
      m_Waves[i] = { k * s * std::cos(phi), k * s * std::sin(phi), k * u };
      m_Phases[i] = 2.0 * Pi * UniformFromCounter(p.seed, 3 * i + 2);
    }
    // Threshold tau such that |g| < tau on a share (1 - porosity) of a fixed sampling of the container.
    std::vector<double> samples, gradients;
    const int n = 64;
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const Vector3 q{ p.center[0] + p.containerRadius * (2.0 * (i + 0.5) / n - 1.0),
                           p.center[1] + p.containerRadius * (2.0 * (j + 0.5) / n - 1.0),
                           p.center[2] + p.containerRadius * (2.0 * (k + 0.5) / n - 1.0) };
          if (Container(q) >= 0)
          {
            samples.push_back(std::abs(Gyroid(q)));
            gradients.push_back(GyroidGradientNorm(q));
          }
        }
      }
    }
    const std::size_t rank = static_cast<std::size_t>((1.0 - p.porosity) * double(samples.size()));
    std::vector<double> sorted = samples;
    std::nth_element(sorted.begin(), sorted.begin() + rank, sorted.end());
    m_Threshold = sorted[rank];
    m_ContainerSamples = samples.size();
    // The plates are |g| < tau: where the field's gradient is |grad g|, a plate is 2 tau / |grad g|
    // thick. Its mean over the samples that lie in a plate is the thickness the generator means
    // (volume-weighted, as local thickness is).
    double sum = 0;
    std::size_t inPlates = 0;
    for (std::size_t i = 0; i < samples.size(); ++i)
    {
      if (samples[i] < m_Threshold && gradients[i] > 0)
      {
        sum += 2.0 * m_Threshold / gradients[i];
        ++inPlates;
      }
    }
    m_PlateThickness = inPlates ? sum / double(inPlates) : 0.0;
  }
  double Evaluate(const Vector3 & p) const override
  {
    // Gradient of the gyroid is about 1.2 * frequency: scale to roughly mm.
    const double sheet = (m_Threshold - std::abs(Gyroid(p))) / (1.2 * m_Frequency);
    return std::min(Container(p), sheet);
  }
  double LipschitzBound() const override { return std::numeric_limits<double>::infinity(); }
  std::string Name() const override { return "bone"; }
  void DescribeFacts(nlohmann::json & facts) const override
  {
    const double R = m_P.containerRadius;
    facts["container"] = m_P.container;
    facts["container_radius"] = R;
    facts["container_volume"] = m_P.container == "ball" ? 4.0 / 3.0 * Pi * R * R * R : 2.0 * Pi * R * R * R;
    facts["center"] = m_P.center;
    facts["period"] = m_P.period;
    facts["target_porosity"] = m_P.porosity;
    facts["target_bone_volume_fraction"] = 1.0 - m_P.porosity;
    facts["gyroid_threshold"] = m_Threshold;
    facts["noise_amplitude"] = m_P.noiseAmplitude;
    facts["threshold_samples"] = m_ContainerSamples;
    facts["bone_volume_expected"] = (1.0 - m_P.porosity) * facts["container_volume"].get<double>();
    // 2 tau / |grad g| averaged over the container samples in the plates (the local plate
    // thickness, exact for a thin plate), and the rougher 2 tau / (1.2 frequency) of Evaluate's scaling.
    facts["plate_thickness_mean"] = m_PlateThickness;
    facts["plate_thickness_nominal"] = 2.0 * m_Threshold / (1.2 * m_Frequency);
  }

private:
  double Container(const Vector3 & p) const
  {
    const double dx = p[0] - m_P.center[0], dy = p[1] - m_P.center[1], dz = p[2] - m_P.center[2];
    if (m_P.container == "ball")
    {
      return m_P.containerRadius - std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    return std::min(m_P.containerRadius - std::hypot(dx, dy), m_P.containerRadius - std::abs(dz));
  }
  double Gyroid(const Vector3 & p) const
  {
    const double x = m_Frequency * p[0], y = m_Frequency * p[1], z = m_Frequency * p[2];
    double g = std::sin(x) * std::cos(y) + std::sin(y) * std::cos(z) + std::sin(z) * std::cos(x);
    double noise = 0.0;
    for (int i = 0; i < 8; ++i)
    {
      noise += std::cos(m_Waves[i][0] * p[0] + m_Waves[i][1] * p[1] + m_Waves[i][2] * p[2] + m_Phases[i]);
    }
    return g + m_P.noiseAmplitude * noise / std::sqrt(8.0);
  }

  /** |grad g| of the field Gyroid returns (noise included), analytically. */
  double GyroidGradientNorm(const Vector3 & p) const
  {
    const double w = m_Frequency;
    const double x = w * p[0], y = w * p[1], z = w * p[2];
    Vector3 g{ w * (std::cos(x) * std::cos(y) - std::sin(z) * std::sin(x)),
               w * (std::cos(y) * std::cos(z) - std::sin(x) * std::sin(y)),
               w * (std::cos(z) * std::cos(x) - std::sin(y) * std::sin(z)) };
    for (int i = 0; i < 8; ++i)
    {
      const double s = -std::sin(m_Waves[i][0] * p[0] + m_Waves[i][1] * p[1] + m_Waves[i][2] * p[2] + m_Phases[i]) *
                       m_P.noiseAmplitude / std::sqrt(8.0);
      for (int a = 0; a < 3; ++a)
      {
        g[a] += s * m_Waves[i][a];
      }
    }
    return std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  }

  TrabecularParameters m_P;
  double m_PlateThickness{ 0.0 };
  double m_Frequency;
  std::array<Vector3, 8> m_Waves{};
  std::array<double, 8> m_Phases{};
  double m_Threshold{ 0.0 };
  std::size_t m_ContainerSamples{ 0 };
};
} // namespace

Matrix3 RotationFromEulerAngles(const Vector3 & degrees)
{
  const double a = degrees[0] * Pi / 180.0, b = degrees[1] * Pi / 180.0, g = degrees[2] * Pi / 180.0;
  const Matrix3 rx{ { { 1, 0, 0 }, { 0, std::cos(a), -std::sin(a) }, { 0, std::sin(a), std::cos(a) } } };
  const Matrix3 ry{ { { std::cos(b), 0, std::sin(b) }, { 0, 1, 0 }, { -std::sin(b), 0, std::cos(b) } } };
  const Matrix3 rz{ { { std::cos(g), -std::sin(g), 0 }, { std::sin(g), std::cos(g), 0 }, { 0, 0, 1 } } };
  auto multiply = [](const Matrix3 & l, const Matrix3 & r)
  {
    Matrix3 m{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          m[i][j] += l[i][k] * r[k][j];
    return m;
  };
  return multiply(rz, multiply(ry, rx));
}

std::unique_ptr<ImplicitShape> MakeEllipsoid(const Vector3 & semiAxes, const Vector3 & center, const Matrix3 & rotation)
{
  return std::make_unique<Ellipsoid>(semiAxes, center, rotation);
}

std::unique_ptr<ImplicitShape> MakeTorus(double majorRadius,
                                         double minorRadius,
                                         const Vector3 & center,
                                         const Matrix3 & rotation)
{
  return std::make_unique<Torus>(majorRadius, minorRadius, center, rotation);
}

std::unique_ptr<ImplicitShape> MakeDoubleTorus(double majorRadius,
                                               double minorRadius,
                                               const Vector3 & center,
                                               const Matrix3 & rotation)
{
  return std::make_unique<DoubleTorus>(majorRadius, minorRadius, center, rotation);
}

std::unique_ptr<ImplicitShape> MakeTrabecularBone(const TrabecularParameters & parameters)
{
  return std::make_unique<TrabecularBone>(parameters);
}

std::uint64_t HashCounter(std::uint64_t seed, std::uint64_t counter)
{
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + counter + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double UniformFromCounter(std::uint64_t seed, std::uint64_t counter)
{
  return static_cast<double>(HashCounter(seed, counter) >> 11) * (1.0 / 9007199254740992.0);
}

double NormalFromCounter(std::uint64_t seed, std::uint64_t counter)
{
  const double u1 = 1.0 - UniformFromCounter(seed, 2 * counter); // in (0, 1]
  const double u2 = UniformFromCounter(seed, 2 * counter + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * Pi * u2);
}

} // namespace dciso
