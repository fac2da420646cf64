#include "dcisoArguments.h"
#include "dcisoAtomicOutput.h"
#include "dcisoCommands.h"
#include "dcisoImageIO.h"
#include "dcisoProgress.h"
#include "itkImplicitShapeImageSource.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace dciso::cli
{
namespace
{
const char * const Summary =
  "Writes a synthetic phantom and its analytic facts (a .json sidecar next to the image).\n"
  "SHAPE is one of: ellipsoid, sphere, torus, double-torus, bone, noise.\n"
  "Shape sizes are in mm; by default the shape is centred in the image and sized from its extent.";

Arguments MakeArguments()
{
  return Arguments("phantom",
                   { { "-o", "IMAGE", "output image (.nrrd, .nii, .nii.gz, .mha, .mhd); the sidecar is IMAGE.json" },
                     { "--size", "NX,NY,NZ", "voxels (default 64,64,64)" },
                     { "--spacing", "SX,SY,SZ", "mm (default 1,1,1)" },
                     { "--origin", "X,Y,Z", "mm (default 0,0,0)" },
                     { "--direction", "9 NUMBERS", "direction matrix row by row (default identity)" },
                     { "--pixel-type", "TYPE", "uchar, short, ushort, float, double (default float; uchar if binary)" },
                     { "--rendering", "MODE", "grey, binary or partial-volume (default grey)" },
                     { "--grey-level", "C", "grey value on the surface (default 100)" },
                     { "--grey-scale", "S", "grey units per voxel of depth (default 20)" },
                     { "--supersampling", "N", "partial volume: subsamples per axis (default 4)" },
                     { "--blur", "SIGMA", "Gaussian blur, mm (default 0)" },
                     { "--noise", "SIGMA", "additive Gaussian noise, grey units (default 0)" },
                     { "--seed", "N", "seed of every random choice (default 1)" },
                     { "--center", "X,Y,Z", "centre of the shape, mm (default: image centre)" },
                     { "--rotation", "AX,AY,AZ", "rotation of the shape, degrees, R = Rz Ry Rx (default 0,0,0)" },
                     { "--semi-axes", "A,B,C", "ellipsoid semi-axes, mm (default 0.4, 0.3, 0.2 of the extent)" },
                     { "--radius", "R", "sphere radius / bone container radius, mm" },
                     { "--radii", "R,r", "torus major and minor radii, mm" },
                     { "--container", "KIND", "bone: ball or cylinder (default cylinder)" },
                     { "--porosity", "P", "bone: share of the container that is not bone (default 0.7)" },
                     { "--period", "MM", "bone: gyroid period, mm (default radius / 3)" },
                     { "--noise-amplitude", "A", "bone: irregularity of the lattice (default 0.3)" },
                     { "--range", "MIN,MAX", "noise: value range (default 0,1000; 0,255 for uchar)" },
                     { "--quiet", "", "no progress bar" } },
                   { "SHAPE" });
}

struct PhantomRequest
{
  std::string shape;
  const Arguments * args;
  dciso::PhantomGeometry geometry;
  std::string output;
  std::string pixelType;
};

struct WritePhantom
{
  const PhantomRequest & request;

  template<typename TPixel>
  int operator()() const
  {
    using ImageType = itk::Image<TPixel, 3>;
    using SourceType = itk::ImplicitShapeImageSource<ImageType>;
    const Arguments & a = *request.args;
    const auto & g = request.geometry;
    const auto extent = g.Extent();
    const double minExtent = std::min({ extent[0], extent[1], extent[2] });
    typename SourceType::Pointer source;
    const std::string & shape = request.shape;
    if (shape == "ellipsoid" || shape == "sphere")
    {
      auto s = itk::EllipsoidImageSource<ImageType>::New();
      if (shape == "sphere")
      {
        s->SetRadius(a.GetDouble("--radius", 0.35 * minExtent));
      }
      else
      {
        s->SetSemiAxes(a.GetTriple("--semi-axes", { 0.4 * extent[0], 0.3 * extent[1], 0.2 * extent[2] }));
      }
      source = s;
    }
    else if (shape == "torus" || shape == "double-torus")
    {
      auto s = itk::TorusImageSource<ImageType>::New();
      const double scale = shape == "torus" ? std::min(extent[0], extent[1]) : extent[0];
      const auto radii = a.GetPair("--radii",
                                   shape == "torus" ? std::array<double, 2>{ 0.25 * scale, 0.1 * scale }
                                                    : std::array<double, 2>{ 0.16 * scale, 0.07 * scale });
      s->SetMajorRadius(radii[0]);
      s->SetMinorRadius(radii[1]);
      s->SetGenus(shape == "torus" ? 1 : 2);
      source = s;
    }
    else if (shape == "bone")
    {
      auto s = itk::TrabecularBoneImageSource<ImageType>::New();
      dciso::TrabecularParameters p;
      p.container = a.Get("--container", "cylinder");
      p.containerRadius = a.GetDouble("--radius", 0.45 * minExtent);
      p.period = a.GetDouble("--period", p.containerRadius / 3.0);
      p.porosity = a.GetDouble("--porosity", 0.7);
      p.noiseAmplitude = a.GetDouble("--noise-amplitude", 0.3);
      s->SetTrabecularParameters(p);
      source = s;
    }
    else if (shape == "noise")
    {
      auto s = itk::NoiseImageSource<ImageType>::New();
      const auto range =
        a.GetPair("--range", sizeof(TPixel) == 1 ? std::array<double, 2>{ 0, 255 } : std::array<double, 2>{ 0, 1000 });
      s->SetMinimum(range[0]);
      s->SetMaximum(range[1]);
      source = s;
    }
    else
    {
      throw UsageError("unknown phantom '" + shape +
                       "': expected ellipsoid, sphere, torus, double-torus, bone or noise");
    }
    typename ImageType::SizeType size;
    typename ImageType::SpacingType spacing;
    typename ImageType::PointType origin;
    typename ImageType::DirectionType direction;
    for (unsigned i = 0; i < 3; ++i)
    {
      size[i] = g.size[i];
      spacing[i] = g.spacing[i];
      origin[i] = g.origin[i];
      for (unsigned j = 0; j < 3; ++j)
      {
        direction[i][j] = g.direction[i][j];
      }
    }
    source->SetSize(size);
    source->SetSpacing(spacing);
    source->SetOrigin(origin);
    source->SetDirection(direction);
    source->SetRendering(dciso::ParsePhantomRendering(a.Get("--rendering", "grey")));
    source->SetGreyLevel(a.GetDouble("--grey-level", 100.0));
    source->SetGreyScale(a.GetDouble("--grey-scale", 20.0));
    source->SetSupersampling(static_cast<unsigned>(a.GetInteger("--supersampling", 4, 1, 16)));
    source->SetBlurSigma(a.GetDouble("--blur", 0.0));
    source->SetNoiseSigma(a.GetDouble("--noise", 0.0));
    source->SetSeed(static_cast<std::uint64_t>(a.GetInteger("--seed", 1, 0, (1LL << 53))));
    if (a.Has("--center"))
    {
      source->SetCenter(a.GetTriple("--center", {}));
    }
    source->SetRotationAngles(a.GetTriple("--rotation", { 0, 0, 0 }));
    const std::string sidecar = source->GetSidecarJSON(); // validates the shape parameters first
    auto progress = ProgressBar::Attach(source, "phantom " + shape, a.Has("--quiet"));
    source->Update();
    dciso::WriteScalarImage<TPixel>(source->GetOutput(), request.output);
    const std::string sidecarPath = dciso::StripExtension(request.output) + ".json";
    try
    {
      dciso::WriteTextFileAtomically(sidecarPath, sidecar);
    }
    catch (...)
    {
      std::filesystem::remove(request.output);
      throw;
    }
    std::cout << "wrote " << request.output << " (" << g.size[0] << "x" << g.size[1] << "x" << g.size[2] << " "
              << request.pixelType << ", " << a.Get("--rendering", "grey") << ", level " << source->GetLevel()
              << ") and " << sidecarPath << "\n";
    return 0;
  }
};
} // namespace

int RunPhantom(const std::vector<std::string> & argv)
{
  Arguments args = MakeArguments();
  args.Parse(argv);
  if (args.HelpRequested())
  {
    std::cout << args.Usage(Summary);
    return 0;
  }
  PhantomRequest request;
  request.shape = args.Positionals()[0];
  request.args = &args;
  if (!args.Has("-o"))
  {
    throw UsageError("'dciso phantom' needs an output image: -o IMAGE");
  }
  request.output = args.Get("-o");
  const std::string ext = dciso::LowerCaseExtension(request.output);
  if (ext != ".nrrd" && ext != ".nhdr" && ext != ".nii" && ext != ".nii.gz" && ext != ".mha" && ext != ".mhd")
  {
    throw UsageError("output image '" + request.output + "': use .nrrd, .nii, .nii.gz, .mha or .mhd");
  }
  const auto size = args.GetTriple("--size", { 64, 64, 64 });
  for (int i = 0; i < 3; ++i)
  {
    if (size[i] < 1 || size[i] != std::floor(size[i]) || size[i] > 1e9)
    {
      throw UsageError("option '--size' expects three positive whole numbers like 64,64,40");
    }
    request.geometry.size[i] = static_cast<std::size_t>(size[i]);
  }
  request.geometry.spacing = args.GetTriple("--spacing", { 1, 1, 1 });
  for (double s : request.geometry.spacing)
  {
    if (!(s > 0))
    {
      throw UsageError("option '--spacing' expects three positive numbers");
    }
  }
  request.geometry.origin = args.GetTriple("--origin", { 0, 0, 0 });
  if (args.Has("--direction"))
  {
    const auto d = args.GetList("--direction", 9);
    for (int i = 0; i < 9; ++i)
    {
      request.geometry.direction[i / 3][i % 3] = d[i];
    }
  }
  const std::string rendering = args.Get("--rendering", "grey");
  request.pixelType = args.Get("--pixel-type", rendering == "binary" ? "uchar" : "float");
  dciso::ScalarPixelType type;
  try
  {
    dciso::ParsePhantomRendering(rendering);
    type = dciso::ParseScalarPixelType(request.pixelType);
  }
  catch (const std::invalid_argument & e)
  {
    throw UsageError(e.what());
  }
  return dciso::DispatchScalarPixelType(type, WritePhantom{ request });
}

} // namespace dciso::cli
