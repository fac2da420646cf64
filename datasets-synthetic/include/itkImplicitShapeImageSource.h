#ifndef itkImplicitShapeImageSource_h
#define itkImplicitShapeImageSource_h

#include "dcisoPhantomRendering.h"

#include <itkGenerateImageSource.h>

#include <memory>
#include <string>

namespace itk
{
/** \class ImplicitShapeImageSource
 * \brief Renders an analytic solid (dciso::ImplicitShape) into an image: grey, binary or
 * partial-volume, optionally blurred and noisy like a micro-CT, with its analytic facts.
 *
 * Size, spacing, origin and direction come from GenerateImageSource. The solid is defined in
 * physical space, so anisotropic spacing and rotated or flipped directions are honoured.
 * GetSidecarJSON() returns the analytic facts (volume, area, Euler characteristic, medial axis)
 * and the level that separates inside from outside. Deterministic for a given seed.
 *
 * Subclasses build the shape from their own parameters (EllipsoidImageSource, ...); this class
 * can also render any shape given with SetShape().
 * \ingroup DcisoSyntheticDatasets
 */
template<typename TOutputImage>
class ITK_TEMPLATE_EXPORT ImplicitShapeImageSource : public GenerateImageSource<TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(ImplicitShapeImageSource);

  using Self = ImplicitShapeImageSource;
  using Superclass = GenerateImageSource<TOutputImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  using OutputImageType = TOutputImage;
  using PixelType = typename TOutputImage::PixelType;
  using RenderingType = dciso::PhantomRendering;

  itkNewMacro(Self);
  itkTypeMacro(ImplicitShapeImageSource, GenerateImageSource);

  void SetShape(std::shared_ptr<const dciso::ImplicitShape> shape)
  {
    m_Shape = std::move(shape);
    this->Modified();
  }

  void SetRendering(RenderingType rendering)
  {
    m_Rendering.rendering = rendering;
    this->Modified();
  }
  RenderingType GetRendering() const { return m_Rendering.rendering; }
  /** Grey rendering: value = GreyLevel + GreyScale * (distance to the boundary in voxels). */
  void SetGreyLevel(double level)
  {
    m_Rendering.greyLevel = level;
    this->Modified();
  }
  double GetGreyLevel() const { return m_Rendering.greyLevel; }
  void SetGreyScale(double scale)
  {
    m_Rendering.greyScale = scale;
    this->Modified();
  }
  double GetGreyScale() const { return m_Rendering.greyScale; }
  /** Partial volume: subsamples per axis (default 4). */
  void SetSupersampling(unsigned s)
  {
    m_Rendering.supersampling = s;
    this->Modified();
  }
  unsigned GetSupersampling() const { return m_Rendering.supersampling; }
  /** Partial volume: the value of a voxel wholly inside; 0 (default) picks 1 for real pixels,
   * 255 for 8-bit and 1000 for 16-bit ones. */
  void SetPartialVolumeScale(double scale)
  {
    m_PartialVolumeScale = scale;
    this->Modified();
  }
  double GetPartialVolumeScale() const { return m_PartialVolumeScale; }
  void SetBlurSigma(double mm)
  {
    m_Rendering.blurSigma = mm;
    this->Modified();
  }
  double GetBlurSigma() const { return m_Rendering.blurSigma; }
  void SetNoiseSigma(double sigma)
  {
    m_Rendering.noiseSigma = sigma;
    this->Modified();
  }
  double GetNoiseSigma() const { return m_Rendering.noiseSigma; }
  void SetSeed(std::uint64_t seed)
  {
    m_Rendering.seed = seed;
    this->Modified();
  }
  std::uint64_t GetSeed() const { return m_Rendering.seed; }

  /** Centre of the solid in physical space; by default the centre of the image grid. */
  void SetCenter(const dciso::Vector3 & center)
  {
    m_Center = center;
    m_UseImageCenter = false;
    this->Modified();
  }
  /** The centre in effect: the image grid's until SetCenter is called. */
  dciso::Vector3 GetCenter() const { return ShapeCenter(); }
  /** Rotation of the solid, R = Rz Ry Rx, angles in degrees. */
  void SetRotationAngles(const dciso::Vector3 & degrees)
  {
    m_RotationAngles = degrees;
    this->Modified();
  }
  dciso::Vector3 GetRotationAngles() const { return m_RotationAngles; }

  /** The rendering parameters in effect (with the partial-volume scale resolved). */
  virtual dciso::RenderingParameters GetRenderingParameters() const;
  /** Inner voxels are those with value >= GetLevel(). */
  double GetLevel() const { return GetRenderingParameters().Level(); }
  dciso::PhantomGeometry GetGeometry() const;
  /** The JSON sidecar of the current parameters. */
  std::string GetSidecarJSON() const;

protected:
  ImplicitShapeImageSource() = default;
  ~ImplicitShapeImageSource() override = default;

  /** The solid to render; subclasses build it from their parameters. */
  virtual std::shared_ptr<const dciso::ImplicitShape> MakeShape() const { return m_Shape; }
  virtual std::string PhantomName() const;

  dciso::Vector3 ShapeCenter() const { return m_UseImageCenter ? GetGeometry().Center() : m_Center; }
  dciso::Matrix3 ShapeRotation() const { return dciso::RotationFromEulerAngles(m_RotationAngles); }

  /** The whole image is always rendered (the blur and the noise need all of it): a request for
   * part of it is enlarged to all of it, and a downstream filter takes its part from there. */
  void EnlargeOutputRequestedRegion(DataObject * output) override;
  void GenerateData() override;
  /** Renders into `values`; the noise source overrides it. */
  virtual void Render(const dciso::PhantomGeometry & geometry, const dciso::RenderingParameters & p, double * values);

  void PrintSelf(std::ostream & os, Indent indent) const override;

private:
  std::shared_ptr<const dciso::ImplicitShape> m_Shape;
  dciso::RenderingParameters m_Rendering;
  double m_PartialVolumeScale{ 0.0 };
  dciso::Vector3 m_Center{ 0, 0, 0 };
  bool m_UseImageCenter{ true };
  dciso::Vector3 m_RotationAngles{ 0, 0, 0 };
};

/** \class EllipsoidImageSource
 * \brief x^2/a^2 + y^2/b^2 + z^2/c^2 <= 1, rotated and centred; a sphere when a = b = c.
 * \ingroup DcisoSyntheticDatasets */
template<typename TOutputImage>
class ITK_TEMPLATE_EXPORT EllipsoidImageSource : public ImplicitShapeImageSource<TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(EllipsoidImageSource);
  using Self = EllipsoidImageSource;
  using Superclass = ImplicitShapeImageSource<TOutputImage>;
  using Pointer = SmartPointer<Self>;
  itkNewMacro(Self);
  itkTypeMacro(EllipsoidImageSource, ImplicitShapeImageSource);

  void SetSemiAxes(const dciso::Vector3 & axes)
  {
    m_SemiAxes = axes;
    this->Modified();
  }
  dciso::Vector3 GetSemiAxes() const { return m_SemiAxes; }
  /** A sphere of this radius. */
  void SetRadius(double r) { SetSemiAxes({ r, r, r }); }

protected:
  EllipsoidImageSource() = default;
  std::shared_ptr<const dciso::ImplicitShape> MakeShape() const override
  {
    return dciso::MakeEllipsoid(m_SemiAxes, this->ShapeCenter(), this->ShapeRotation());
  }

private:
  dciso::Vector3 m_SemiAxes{ 10, 8, 6 };
};

/** \class TorusImageSource
 * \brief A solid torus (genus 1), or with SetGenus(2) the double torus of two overlapping tori.
 * \ingroup DcisoSyntheticDatasets */
template<typename TOutputImage>
class ITK_TEMPLATE_EXPORT TorusImageSource : public ImplicitShapeImageSource<TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(TorusImageSource);
  using Self = TorusImageSource;
  using Superclass = ImplicitShapeImageSource<TOutputImage>;
  using Pointer = SmartPointer<Self>;
  itkNewMacro(Self);
  itkTypeMacro(TorusImageSource, ImplicitShapeImageSource);

  itkSetMacro(MajorRadius, double);
  itkGetConstMacro(MajorRadius, double);
  itkSetMacro(MinorRadius, double);
  itkGetConstMacro(MinorRadius, double);
  /** 1 (torus) or 2 (double torus). */
  itkSetClampMacro(Genus, unsigned, 1, 2);
  itkGetConstMacro(Genus, unsigned);

protected:
  TorusImageSource() = default;
  std::shared_ptr<const dciso::ImplicitShape> MakeShape() const override
  {
    return m_Genus == 1
             ? dciso::MakeTorus(m_MajorRadius, m_MinorRadius, this->ShapeCenter(), this->ShapeRotation())
             : dciso::MakeDoubleTorus(m_MajorRadius, m_MinorRadius, this->ShapeCenter(), this->ShapeRotation());
  }

private:
  double m_MajorRadius{ 10.0 };
  double m_MinorRadius{ 4.0 };
  unsigned m_Genus{ 1 };
};

/** \class TrabecularBoneImageSource
 * \brief A bone-like phantom: plates of a thresholded, noise-modulated gyroid inside a ball or a
 * cylinder, with a target porosity. Grey with blur and noise, it looks like a micro-CT.
 * \ingroup DcisoSyntheticDatasets */
template<typename TOutputImage>
class ITK_TEMPLATE_EXPORT TrabecularBoneImageSource : public ImplicitShapeImageSource<TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(TrabecularBoneImageSource);
  using Self = TrabecularBoneImageSource;
  using Superclass = ImplicitShapeImageSource<TOutputImage>;
  using Pointer = SmartPointer<Self>;
  itkNewMacro(Self);
  itkTypeMacro(TrabecularBoneImageSource, ImplicitShapeImageSource);

  /** Centre is taken from SetCenter() (or the image centre); the seed from SetSeed(). */
  void SetTrabecularParameters(const dciso::TrabecularParameters & p)
  {
    m_Parameters = p;
    this->Modified();
  }
  dciso::TrabecularParameters GetTrabecularParameters() const { return m_Parameters; }

protected:
  TrabecularBoneImageSource() = default;
  std::shared_ptr<const dciso::ImplicitShape> MakeShape() const override
  {
    dciso::TrabecularParameters p = m_Parameters;
    p.center = this->ShapeCenter();
    p.seed = this->GetRenderingParameters().seed;
    return dciso::MakeTrabecularBone(p);
  }

private:
  dciso::TrabecularParameters m_Parameters;
};

/** \class NoiseImageSource
 * \brief Uniform seeded noise in [Minimum, Maximum), optionally blurred: stress tests.
 * \ingroup DcisoSyntheticDatasets */
template<typename TOutputImage>
class ITK_TEMPLATE_EXPORT NoiseImageSource : public ImplicitShapeImageSource<TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(NoiseImageSource);
  using Self = NoiseImageSource;
  using Superclass = ImplicitShapeImageSource<TOutputImage>;
  using Pointer = SmartPointer<Self>;
  itkNewMacro(Self);
  itkTypeMacro(NoiseImageSource, ImplicitShapeImageSource);

  itkSetMacro(Minimum, double);
  itkGetConstMacro(Minimum, double);
  itkSetMacro(Maximum, double);
  itkGetConstMacro(Maximum, double);

  /** The level of a noise volume is the middle of its range. */
  dciso::RenderingParameters GetRenderingParameters() const override
  {
    dciso::RenderingParameters p = Superclass::GetRenderingParameters();
    p.rendering = dciso::PhantomRendering::Grey;
    p.greyLevel = 0.5 * (m_Minimum + m_Maximum);
    return p;
  }

protected:
  NoiseImageSource() = default;
  std::string PhantomName() const override { return "noise"; }
  void Render(const dciso::PhantomGeometry & geometry, const dciso::RenderingParameters & p, double * values) override
  {
    dciso::RenderNoise(geometry, m_Minimum, m_Maximum, p, values, this->GetMultiThreader());
  }

private:
  double m_Minimum{ 0.0 };
  double m_Maximum{ 1000.0 };
};
} // namespace itk

namespace dciso
{
/** Renders a configured phantom source on a grid of `size` voxels of `spacing` and returns the
 * image, disconnected from the pipeline. */
template<typename TSource>
typename TSource::OutputImageType::Pointer RenderPhantom(TSource * source,
                                                         const std::array<unsigned, 3> & size,
                                                         const std::array<double, 3> & spacing = { 1, 1, 1 })
{
  typename TSource::SizeType s;
  typename TSource::SpacingType sp;
  for (unsigned i = 0; i < 3; ++i)
  {
    s[i] = size[i];
    sp[i] = spacing[i];
  }
  source->SetSize(s);
  source->SetSpacing(sp);
  source->Update();
  typename TSource::OutputImageType::Pointer image = source->GetOutput();
  image->DisconnectPipeline();
  return image;
}
} // namespace dciso

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkImplicitShapeImageSource.hxx"
#endif

#include <itkImage.h>

namespace itk
{
// Compiled once in the library for the supported pixel types.
extern template class ImplicitShapeImageSource<Image<unsigned char, 3>>;
extern template class ImplicitShapeImageSource<Image<short, 3>>;
extern template class ImplicitShapeImageSource<Image<unsigned short, 3>>;
extern template class ImplicitShapeImageSource<Image<float, 3>>;
extern template class ImplicitShapeImageSource<Image<double, 3>>;
} // namespace itk

#endif
