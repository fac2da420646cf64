#include "dcisoPhantomRendering.h"

#include <itkMultiThreaderBase.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace dciso
{
namespace
{
template<typename F>
void ForEachSlice(itk::MultiThreaderBase * threader, std::size_t n, F && f)
{
  if (threader == nullptr)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      f(i);
    }
    return;
  }
  threader->ParallelizeArray(
    0, n, [&f](itk::SizeValueType i) { f(static_cast<std::size_t>(i)); }, nullptr);
}

void GaussianBlur(const PhantomGeometry & g, double sigmaMm, double * values, itk::MultiThreaderBase * threader)
{
  const std::size_t nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const std::size_t stride[3] = { 1, nx, nx * ny };
  const std::size_t n[3] = { nx, ny, nz };
  for (int axis = 0; axis < 3; ++axis)
  {
    const double sigma = sigmaMm / g.spacing[axis];
    if (sigma < 1e-3)
    {
      continue;
    }
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    std::vector<double> kernel(2 * radius + 1);
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i)
    {
      sum += kernel[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
    }
    for (double & k : kernel)
    {
      k /= sum;
    }
    // Lines along `axis`, indexed by the other two coordinates; clamp-to-edge borders.
    const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
    ForEachSlice(threader,
                 n[v],
                 [&](std::size_t b)
                 {
                   std::vector<double> line(n[axis]);
                   for (std::size_t a = 0; a < n[u]; ++a)
                   {
                     double * start = values + a * stride[u] + b * stride[v];
                     for (std::size_t i = 0; i < n[axis]; ++i)
                     {
                       line[i] = start[i * stride[axis]];
                     }
                     for (std::size_t i = 0; i < n[axis]; ++i)
                     {
                       double acc = 0.0;
                       for (int k = -radius; k <= radius; ++k)
                       {
                         const long j = std::clamp<long>(long(i) + k, 0, long(n[axis]) - 1);
                         acc += kernel[k + radius] * line[j];
                       }
                       start[i * stride[axis]] = acc;
                     }
                   }
                 });
  }
}

void BlurAndAddNoise(const PhantomGeometry & g,
                     const RenderingParameters & p,
                     double * values,
                     itk::MultiThreaderBase * threader)
{
  if (p.blurSigma > 0)
  {
    GaussianBlur(g, p.blurSigma, values, threader);
  }
  if (p.noiseSigma > 0)
  {
    const std::size_t total = g.size[0] * g.size[1] * g.size[2];
    for (std::size_t i = 0; i < total; ++i)
    {
      values[i] += p.noiseSigma * NormalFromCounter(p.seed ^ 0xB0E5ull, i);
    }
  }
}

void CheckGeometry(const PhantomGeometry & g)
{
  for (int i = 0; i < 3; ++i)
  {
    if (g.size[i] == 0)
    {
      throw std::invalid_argument("phantom size must be positive along every axis");
    }
    if (!(g.spacing[i] > 0) || !std::isfinite(g.spacing[i]))
    {
      throw std::invalid_argument("phantom spacing must be positive along every axis");
    }
  }
}
} // namespace

std::string ToString(PhantomRendering rendering)
{
  switch (rendering)
  {
    case PhantomRendering::Grey:
      return "grey";
    case PhantomRendering::Binary:
      return "binary";
    case PhantomRendering::PartialVolume:
      return "partial-volume";
  }
  return "unknown";
}

PhantomRendering ParsePhantomRendering(const std::string & text)
{
  for (const auto r : { PhantomRendering::Grey, PhantomRendering::Binary, PhantomRendering::PartialVolume })
  {
    if (text == ToString(r))
    {
      return r;
    }
  }
  throw std::invalid_argument("invalid rendering '" + text + "': expected grey, binary or partial-volume");
}

Vector3 PhantomGeometry::IndexToPhysical(double i, double j, double k) const
{
  const double s[3] = { i * spacing[0], j * spacing[1], k * spacing[2] };
  Vector3 p;
  for (int r = 0; r < 3; ++r)
  {
    p[r] = origin[r] + direction[r][0] * s[0] + direction[r][1] * s[1] + direction[r][2] * s[2];
  }
  return p;
}

Vector3 PhantomGeometry::Center() const
{
  return IndexToPhysical(0.5 * (double(size[0]) - 1), 0.5 * (double(size[1]) - 1), 0.5 * (double(size[2]) - 1));
}

Vector3 PhantomGeometry::Extent() const
{
  return { spacing[0] * (double(size[0]) - 1), spacing[1] * (double(size[1]) - 1), spacing[2] * (double(size[2]) - 1) };
}

double RenderingParameters::Level() const
{
  switch (rendering)
  {
    case PhantomRendering::Grey:
      return greyLevel;
    case PhantomRendering::Binary:
      return 0.5;
    case PhantomRendering::PartialVolume:
      return 0.5 * partialVolumeScale;
  }
  return 0.0;
}

void RenderShape(const ImplicitShape & shape,
                 const PhantomGeometry & g,
                 const RenderingParameters & p,
                 double * values,
                 itk::MultiThreaderBase * threader)
{
  CheckGeometry(g);
  const double minSpacing = std::min({ g.spacing[0], g.spacing[1], g.spacing[2] });
  const double halfDiagonal =
    0.5 * std::sqrt(g.spacing[0] * g.spacing[0] + g.spacing[1] * g.spacing[1] + g.spacing[2] * g.spacing[2]);
  const unsigned s = std::max(1u, p.supersampling);
  const double lipschitz = shape.LipschitzBound();
  ForEachSlice(threader,
               g.size[2],
               [&](std::size_t k)
               {
                 for (std::size_t j = 0; j < g.size[1]; ++j)
                 {
                   double * row = values + g.size[0] * (j + g.size[1] * k);
                   for (std::size_t i = 0; i < g.size[0]; ++i)
                   {
                     const double f = shape.Evaluate(g.IndexToPhysical(double(i), double(j), double(k)));
                     switch (p.rendering)
                     {
                       case PhantomRendering::Grey:
                         row[i] = p.greyLevel + p.greyScale * f / minSpacing;
                         break;
                       case PhantomRendering::Binary:
                         row[i] = f >= 0 ? 1.0 : 0.0;
                         break;
                       case PhantomRendering::PartialVolume:
                       {
                         if (std::isfinite(lipschitz) && std::abs(f) > lipschitz * halfDiagonal)
                         {
                           row[i] = f > 0 ? p.partialVolumeScale : 0.0;
                           break;
                         }
                         unsigned inside = 0;
                         for (unsigned c = 0; c < s; ++c)
                           for (unsigned b = 0; b < s; ++b)
                             for (unsigned a = 0; a < s; ++a)
                             {
                               const double o[3] = { (a + 0.5) / s - 0.5, (b + 0.5) / s - 0.5, (c + 0.5) / s - 0.5 };
                               inside += shape.Evaluate(g.IndexToPhysical(i + o[0], j + o[1], k + o[2])) >= 0;
                             }
                         row[i] = p.partialVolumeScale * double(inside) / double(s * s * s);
                         break;
                       }
                     }
                   }
                 }
               });
  BlurAndAddNoise(g, p, values, threader);
}

void RenderNoise(const PhantomGeometry & g,
                 double minimum,
                 double maximum,
                 const RenderingParameters & p,
                 double * values,
                 itk::MultiThreaderBase * threader)
{
  CheckGeometry(g);
  if (!(maximum > minimum))
  {
    throw std::invalid_argument("noise range must have maximum > minimum");
  }
  const std::size_t total = g.size[0] * g.size[1] * g.size[2];
  for (std::size_t i = 0; i < total; ++i)
  {
    values[i] = minimum + (maximum - minimum) * UniformFromCounter(p.seed, i);
  }
  BlurAndAddNoise(g, p, values, threader);
}

std::string PhantomSidecarJSON(const std::string & phantomName,
                               const ImplicitShape * shape,
                               const PhantomGeometry & g,
                               const RenderingParameters & p,
                               const std::string & pixelType)
{
  nlohmann::json j;
  j["phantom"] = phantomName;
  j["generator"] = "dciso phantom";
  j["pixel_type"] = pixelType;
  j["rendering"] = ToString(p.rendering);
  j["level"] = p.Level();
  j["inner"] = "value >= level";
  j["size"] = g.size;
  j["spacing"] = g.spacing;
  j["origin"] = g.origin;
  j["direction"] = { g.direction[0], g.direction[1], g.direction[2] };
  j["seed"] = p.seed;
  j["units"] = "mm";
  if (p.rendering == PhantomRendering::Grey)
  {
    j["grey_scale_per_voxel"] = p.greyScale;
  }
  if (p.rendering == PhantomRendering::PartialVolume)
  {
    j["supersampling"] = p.supersampling;
    j["partial_volume_scale"] = p.partialVolumeScale;
  }
  j["blur_sigma_mm"] = p.blurSigma;
  j["noise_sigma"] = p.noiseSigma;
  if (shape != nullptr)
  {
    nlohmann::json facts;
    shape->DescribeFacts(facts);
    j.update(facts);
  }
  return j.dump(2) + "\n";
}

} // namespace dciso
