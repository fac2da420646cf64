#include "dcisoValidationCases.h"

#include "itkImplicitShapeImageSource.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace dciso::validation
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
using Matrix = std::array<std::array<double, 3>, 3>;

const Matrix Identity{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
/** y flipped: a direction with det -1, as LPS-to-RAS conversions give. */
const Matrix FlipY{ { { 1, 0, 0 }, { 0, -1, 0 }, { 0, 0, 1 } } };

/** The rotation by `degrees` about `axis` (Rodrigues). */
Matrix AxisRotation(Vector3 axis, double degrees)
{
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double & a : axis)
  {
    a /= n;
  }
  const double c = std::cos(degrees * Pi / 180), s = std::sin(degrees * Pi / 180), t = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return { { { t * x * x + c, t * x * y - s * z, t * x * z + s * y },
             { t * x * y + s * z, t * y * y + c, t * y * z - s * x },
             { t * x * z - s * y, t * y * z + s * x, t * z * z + c } } };
}

Vector3 ToLocal(const Vector3 & p, const Vector3 & centre, const Matrix & r)
{
  const Vector3 d{ p[0] - centre[0], p[1] - centre[1], p[2] - centre[2] };
  return { r[0][0] * d[0] + r[1][0] * d[1] + r[2][0] * d[2],
           r[0][1] * d[0] + r[1][1] * d[1] + r[2][1] * d[2],
           r[0][2] * d[0] + r[1][2] * d[1] + r[2][2] * d[2] };
}

/** Where a case's voxels are: a grid of `spacing` and `direction`, large enough to hold a box of
 * `extent` mm (in the grid's axes) around `centre` with two voxels to spare, the shape centred a
 * fraction of a voxel off the grid's symmetry. */
struct Grid
{
  ImageType::SizeType size;
  ImageType::SpacingType spacing;
  ImageType::PointType origin;
  ImageType::DirectionType direction;
  Vector3 centre; // the shape's centre, physical
};

Grid MakeGrid(const Vector3 & extent, const Vector3 & spacing, const Matrix & direction)
{
  Grid g;
  const Vector3 offset{ 0.37, 0.21, 0.13 }; // voxels: off every symmetry of the grid
  Vector3 half;                             // index of the grid centre
  for (unsigned a = 0; a < 3; ++a)
  {
    g.size[a] = static_cast<itk::SizeValueType>(std::ceil(extent[a] / spacing[a])) + 5;
    g.spacing[a] = spacing[a];
    half[a] = 0.5 * double(g.size[a] - 1) + offset[a];
    for (unsigned b = 0; b < 3; ++b)
    {
      g.direction[a][b] = direction[a][b];
    }
  }
  // Origin chosen far from 0, as scanners do; the shape sits at the grid's (offset) centre.
  const Vector3 origin{ -118.7, -132.2, 22.8 };
  for (unsigned a = 0; a < 3; ++a)
  {
    g.origin[a] = origin[a];
    g.centre[a] = origin[a];
    for (unsigned b = 0; b < 3; ++b)
    {
      g.centre[a] += direction[a][b] * spacing[b] * half[b];
    }
  }
  return g;
}

ImageType::Pointer Render(std::shared_ptr<const ImplicitShape> shape,
                          const Grid & g,
                          PhantomRendering rendering,
                          double * level,
                          double blur = 0,
                          double noise = 0)
{
  auto source = itk::ImplicitShapeImageSource<ImageType>::New();
  source->SetShape(std::move(shape));
  source->SetRendering(rendering);
  source->SetBlurSigma(blur);
  source->SetNoiseSigma(noise);
  source->SetSize(g.size);
  source->SetSpacing(g.spacing);
  source->SetOrigin(g.origin);
  source->SetDirection(g.direction);
  source->Update();
  *level = source->GetLevel();
  ImageType::Pointer image = source->GetOutput();
  image->DisconnectPipeline();
  return image;
}

/** The area of an ellipsoid, integrated over its parametrisation by the midpoint rule (periodic
 * in phi, hence spectrally accurate there; about 1e-7 relative in theta with these counts). */
double EllipsoidArea(const Vector3 & axes)
{
  constexpr int Theta = 2000, Phi = 2000;
  const double a = axes[0], b = axes[1], c = axes[2];
  double sum = 0;
  for (int i = 0; i < Theta; ++i)
  {
    const double theta = Pi * (i + 0.5) / Theta, s = std::sin(theta), co = std::cos(theta);
    double ring = 0;
    for (int j = 0; j < Phi; ++j)
    {
      const double phi = 2 * Pi * (j + 0.5) / Phi, cp = std::cos(phi), sp = std::sin(phi);
      ring += std::sqrt(b * b * c * c * s * s * cp * cp + a * a * c * c * s * s * sp * sp + a * a * b * b * co * co);
    }
    sum += s * ring;
  }
  return sum * (Pi / Theta) * (2 * Pi / Phi);
}

/** An ellipsoid case, with its facts and its exact distance. */
ValidationCase Ellipsoid(const std::string & name,
                         const std::string & family,
                         const Vector3 & axes,
                         const Vector3 & spacing,
                         const Matrix & direction,
                         const Matrix & rotation,
                         PhantomRendering rendering,
                         unsigned resolution)
{
  const double reach = 2 * *std::max_element(axes.begin(), axes.end());
  const Grid g = MakeGrid({ reach, reach, reach }, spacing, direction);
  ValidationCase c;
  c.name = name;
  c.family = family;
  c.resolution = resolution;
  c.binary = rendering == PhantomRendering::Binary;
  c.image = Render(MakeEllipsoid(axes, g.centre, rotation), g, rendering, &c.level);
  c.volume = 4.0 / 3.0 * Pi * axes[0] * axes[1] * axes[2];
  c.area = EllipsoidArea(axes);
  c.knownEuler = true;
  c.surfaceEuler = 2;
  const Vector3 centre = g.centre;
  c.distance = [centre, rotation, axes](const Vector3 & p)
  { return DistanceToEllipsoid(ToLocal(p, centre, rotation), axes); };
  return c;
}

ValidationCase Torus(unsigned genus, unsigned resolution)
{
  const double major = 9, minor = 3.5;
  const double h = 2 * (major + minor) / resolution;
  const Vector3 extent = genus == 1 ? Vector3{ 2 * (major + minor), 2 * (major + minor), 2 * minor }
                                    : Vector3{ 2 * (2 * major + minor), 2 * (major + minor), 2 * minor };
  const Grid g = MakeGrid(extent, { h, h, h }, Identity);
  ValidationCase c;
  c.name = (genus == 1 ? "torus " : "double torus ") + std::to_string(resolution);
  c.family = genus == 1 ? "torus" : "double torus";
  c.resolution = resolution;
  c.image =
    Render(genus == 1 ? MakeTorus(major, minor, g.centre, Identity) : MakeDoubleTorus(major, minor, g.centre, Identity),
           g,
           PhantomRendering::Grey,
           &c.level);
  c.knownEuler = true;
  c.surfaceEuler = genus == 1 ? 0 : -2;
  if (genus == 1)
  {
    c.area = 4 * Pi * Pi * major * minor;
    c.volume = 2 * Pi * Pi * major * minor * minor;
    const Vector3 centre = g.centre;
    c.distance = [centre, major, minor](const Vector3 & p)
    {
      const Vector3 q = ToLocal(p, centre, Identity);
      return std::abs(std::hypot(std::hypot(q[0], q[1]) - major, q[2]) - minor);
    };
  }
  return c;
}

ValidationCase Bone(double porosity)
{
  TrabecularParameters p;
  p.containerRadius = 10;
  p.period = 8; // plates 2 to 3 voxels thick: at 5 mm and porosity 0.8 the blur left 54 vertices
  p.porosity = porosity;
  const double h = 0.25;
  const Grid g = MakeGrid({ 20, 20, 20 }, { h, h, h }, Identity);
  p.center = g.centre;
  ValidationCase c;
  c.name = "bone, porosity " + std::to_string(porosity).substr(0, 4) + ", period 8 mm, blur 0.35 mm, noise 2";
  c.family = "bone";
  c.resolution = 80;
  c.image = Render(MakeTrabecularBone(p), g, PhantomRendering::Grey, &c.level, 0.35, 2.0);
  return c;
}

/** Two disjoint balls labelled 1 and 2 in one map, each extracted by its label. */
std::vector<ValidationCase> LabelMap(unsigned resolution)
{
  const double radius = 5, gap = 6.5;
  const double h = 2 * (gap + radius) / resolution;
  const Grid g = MakeGrid({ 2 * (gap + radius), 2 * radius, 2 * radius }, { h, h, h }, Identity);
  ImageType::Pointer map;
  for (int label = 1; label <= 2; ++label)
  {
    const Vector3 centre{ g.centre[0] + (label == 1 ? -gap : gap), g.centre[1], g.centre[2] };
    double level = 0;
    const auto ball =
      Render(MakeEllipsoid({ radius, radius, radius }, centre, Identity), g, PhantomRendering::Binary, &level);
    if (!map)
    {
      map = ball; // label 1's rendering becomes the map
      for (std::size_t i = 0; i < map->GetBufferedRegion().GetNumberOfPixels(); ++i)
      {
        map->GetBufferPointer()[i] = map->GetBufferPointer()[i] >= level ? 1.0f : 0.0f;
      }
    }
    else
    {
      for (std::size_t i = 0; i < map->GetBufferedRegion().GetNumberOfPixels(); ++i)
      {
        map->GetBufferPointer()[i] = ball->GetBufferPointer()[i] >= level ? 2.0f : map->GetBufferPointer()[i];
      }
    }
  }
  std::vector<ValidationCase> out;
  for (int label = 1; label <= 2; ++label)
  {
    ValidationCase c;
    c.name = "label map " + std::to_string(resolution) + ", label " + std::to_string(label);
    c.family = "label map";
    c.resolution = resolution;
    c.image = map;
    c.level = label;
    c.byLabel = true;
    c.area = 4 * Pi * radius * radius;
    c.volume = 4.0 / 3.0 * Pi * radius * radius * radius;
    c.knownEuler = true;
    c.surfaceEuler = 2;
    const Vector3 centre{ g.centre[0] + (label == 1 ? -gap : gap), g.centre[1], g.centre[2] };
    c.distance = [centre, radius](const Vector3 & p)
    { return std::abs(std::hypot(p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]) - radius); };
    out.push_back(c);
  }
  return out;
}
} // namespace

IndexToPhysical GeometryOf(const ImageType * image)
{
  IndexToPhysical::Vector origin, spacing;
  IndexToPhysical::Matrix direction;
  for (unsigned a = 0; a < 3; ++a)
  {
    origin[a] = image->GetOrigin()[a];
    spacing[a] = image->GetSpacing()[a];
    for (unsigned b = 0; b < 3; ++b)
    {
      direction[a][b] = image->GetDirection()[a][b];
    }
  }
  return IndexToPhysical(origin, spacing, direction);
}

double DistanceToEllipsoid(const Vector3 & local, const Vector3 & semiAxes)
{
  // The nearest point x of the boundary satisfies x_i = a_i^2 q_i / (t + a_i^2) with
  // F(t) = sum (a_i q_i / (t + a_i^2))^2 = 1; F decreases on t > -min a_i^2 (q in the first octant).
  Vector3 q, a = semiAxes;
  for (int i = 0; i < 3; ++i)
  {
    q[i] = std::max(std::abs(local[i]), 1e-300);
  }
  const double smallest = std::min({ a[0] * a[0], a[1] * a[1], a[2] * a[2] });
  const auto F = [&](double t)
  {
    double s = 0;
    for (int i = 0; i < 3; ++i)
    {
      const double r = a[i] * q[i] / (t + a[i] * a[i]);
      s += r * r;
    }
    return s - 1;
  };
  double low = -smallest, high = std::max(1.0, std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) * a[0]);
  while (F(high) > 0)
  {
    high *= 2;
  }
  for (int k = 0; k < 200 && high - low > 1e-15 * (std::abs(high) + std::abs(low)); ++k)
  {
    const double mid = 0.5 * (low + high);
    (F(mid) > 0 ? low : high) = mid;
  }
  const double t = 0.5 * (low + high);
  double d2 = 0;
  for (int i = 0; i < 3; ++i)
  {
    const double x = a[i] * a[i] * q[i] / (t + a[i] * a[i]);
    d2 += (q[i] - x) * (q[i] - x);
  }
  return std::sqrt(d2);
}

std::vector<ValidationCase> MakeValidationCases(const std::vector<unsigned> & resolutions)
{
  std::vector<ValidationCase> cases;
  const Vector3 axes{ 12, 8, 5 };
  const Matrix tilted = RotationFromEulerAngles({ 20, 30, 40 });
  const Matrix oblique = AxisRotation({ 1, 2, 3 }, 23);
  for (const unsigned n : resolutions)
  {
    const double h = 24.0 / n; // voxels across the longest diameter, 24 mm
    const std::string at = " " + std::to_string(n);
    for (const auto rendering : { PhantomRendering::Grey, PhantomRendering::Binary, PhantomRendering::PartialVolume })
    {
      cases.push_back(Ellipsoid(ToString(rendering) + " ellipsoid" + at,
                                "ellipsoid " + ToString(rendering),
                                axes,
                                { h, h, h },
                                Identity,
                                Identity,
                                rendering,
                                n));
    }
    // The grey ellipsoid under other voxels and orientations: name, family, voxel height in h,
    // direction matrix, rotation of the solid.
    const struct
    {
      const char * name;
      const char * family;
      double height;
      const Matrix & direction;
      const Matrix & rotation;
    } variants[] = {
      { ", voxels h x h x 4h", "ellipsoid anisotropic", 4, Identity, Identity },
      { ", rotated", "ellipsoid rotated", 1, Identity, tilted },
      { ", rotated, direction y flipped", "ellipsoid flipped", 1, FlipY, tilted },
      { ", rotated, oblique direction", "ellipsoid oblique", 1, oblique, tilted },
    };
    for (const auto & v : variants)
    {
      cases.push_back(Ellipsoid("grey ellipsoid" + at + v.name,
                                v.family,
                                axes,
                                { h, h, v.height * h },
                                v.direction,
                                v.rotation,
                                PhantomRendering::Grey,
                                n));
    }
    cases.push_back(Ellipsoid("prolate spheroid 12 x 6 x 6" + at,
                              "prolate spheroid",
                              { 12, 6, 6 },
                              { h, h, h },
                              Identity,
                              Identity,
                              PhantomRendering::Grey,
                              n));
    cases.push_back(Ellipsoid("oblate spheroid 10 x 10 x 5" + at,
                              "oblate spheroid",
                              { 10, 10, 5 },
                              { 20.0 / n, 20.0 / n, 20.0 / n },
                              Identity,
                              Identity,
                              PhantomRendering::Grey,
                              n));
    cases.push_back(Torus(1, n));
    cases.push_back(Torus(2, n));
    for (auto & c : LabelMap(n))
    {
      cases.push_back(c);
    }
  }
  cases.push_back(Bone(0.6));
  cases.push_back(Bone(0.7));
  {
    auto noise = itk::NoiseImageSource<ImageType>::New();
    ValidationCase c;
    c.name = "uniform noise 20^3, level 500";
    c.family = "noise";
    c.image = RenderPhantom(noise.GetPointer(), { 20, 20, 20 });
    c.level = 500;
    c.resolution = 20;
    cases.push_back(c);
  }
  return cases;
}
} // namespace dciso::validation
