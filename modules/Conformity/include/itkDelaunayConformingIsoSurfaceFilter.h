#ifndef itkDelaunayConformingIsoSurfaceFilter_h
#define itkDelaunayConformingIsoSurfaceFilter_h

#include "dcisoConformingIsoSurface.h"
#include "dcisoMeshTypes.h"

#include <itkImageToMeshFilter.h>
#include <itkMesh.h>

#include <ostream>
#include <string>

namespace dciso
{
std::ostream & operator<<(std::ostream & os, ConnectednessPair pair);
std::ostream & operator<<(std::ostream & os, TriangulationMode mode);
/** "hull" or "conforming"; throws std::invalid_argument otherwise. */
TriangulationMode ParseTriangulationMode(const std::string & text);
} // namespace dciso

namespace itk
{
/** \class DelaunayConformingIsoSurfaceFilter
 * \brief The iso-surface of Attali & Lachaud (ICIAP 1999) as a closed, oriented triangle mesh.
 *
 * Inner voxels are those with value >= Level (or == Label with SelectLabel on); voxels outside
 * the image are outer, so the surface is always closed. Within each 8-cube, C-vertices sit on the
 * edges between inner and outer voxels (linear interpolation, t clamped into
 * [dciso::EdgeParameterEpsilon, 1 - eps]), C-edges follow the ConnectednessPair (6,18), (6,26),
 * (18,6) or (26,6), and each C-loop is triangulated on its local C-convex hull with exact
 * predicates (TriangulationMode Hull), or with facets of the 3D Delaunay triangulation of all
 * C-vertices with Steiner points where needed (TriangulationMode Conforming, the default). The
 * topology of the surface follows the pair; both modes give the same topology.
 *
 * The output (by default dciso::SurfaceMesh, with double coordinates) is in physical coordinates
 * (spacing, origin, direction); with a flipped direction
 * matrix the triangles are reversed so that they keep pointing outward. Vertices are shared: one
 * per grid edge. The result does not depend on the number of work units.
 *
 * Supported pixel types (explicitly instantiated): unsigned char, short, unsigned short, float,
 * double. A non-orthogonal direction matrix or a NaN voxel raises an itk::ExceptionObject.
 *
 * \ingroup DcisoIsoSurface
 */
template<typename TInputImage, typename TOutputMesh = dciso::SurfaceMesh>
class ITK_TEMPLATE_EXPORT DelaunayConformingIsoSurfaceFilter : public ImageToMeshFilter<TInputImage, TOutputMesh>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(DelaunayConformingIsoSurfaceFilter);

  using Self = DelaunayConformingIsoSurfaceFilter;
  using Superclass = ImageToMeshFilter<TInputImage, TOutputMesh>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(DelaunayConformingIsoSurfaceFilter, ImageToMeshFilter);

  using InputImageType = TInputImage;
  using InputPixelType = typename InputImageType::PixelType;
  using OutputMeshType = TOutputMesh;
  using ConnectednessPairType = dciso::ConnectednessPair;
  using TriangulationModeType = dciso::TriangulationMode;

  static_assert(TInputImage::ImageDimension == 3, "DelaunayConformingIsoSurfaceFilter needs a 3D image");
  static_assert(TOutputMesh::PointDimension == 3, "DelaunayConformingIsoSurfaceFilter needs a 3D mesh");

  /** The level C: inner voxels have value >= C. */
  itkSetMacro(Level, double);
  itkGetConstMacro(Level, double);

  itkSetMacro(ConnectednessPair, ConnectednessPairType);
  itkGetConstMacro(ConnectednessPair, ConnectednessPairType);
  /** "6,18", "6,26", "18,6" or "26,6"; anything else throws itk::ExceptionObject. */
  void SetConnectednessPair(const std::string & pair);

  itkSetMacro(TriangulationMode, TriangulationModeType);
  itkGetConstMacro(TriangulationMode, TriangulationModeType);

  /** Select one label of a label map: inner voxels are those with value == Label. */
  itkSetMacro(SelectLabel, bool);
  itkGetConstMacro(SelectLabel, bool);
  itkBooleanMacro(SelectLabel);
  itkSetMacro(Label, double);
  itkGetConstMacro(Label, double);

  /** Statistics of the last update. */
  itkGetConstMacro(NumberOfSurfaceCubes, SizeValueType);
  itkGetConstMacro(NumberOfTubes, SizeValueType);
  itkGetConstMacro(NumberOfTieTriangles, SizeValueType);
  itkGetConstMacro(NumberOfTriangulationFailures, SizeValueType);
  /** Conforming mode: loops of 4 or more (and tubes) triangulated with Delaunay facets directly;
   * Steiner points added where no such triangulation existed; patches of several neighbouring
   * loops triangulated again together where one loop alone had no surface of facets (a last
   * resort); patches subdivided, with points on their own triangles, where no merge found one
   * (the resort after it); loops still not conforming after the refinement (0 unless refinement
   * gave up); and how many output triangles are Delaunay facets (equal to the number of cells
   * when the surface conforms). The Steiner points are the output's last NumberOfSteinerPoints
   * points, after the C-vertices. */
  itkGetConstMacro(NumberOfConformingLoops, SizeValueType);
  itkGetConstMacro(NumberOfSteinerPoints, SizeValueType);
  itkGetConstMacro(NumberOfMergedPatches, SizeValueType);
  itkGetConstMacro(NumberOfSubdividedPatches, SizeValueType);
  /** Three strategies of the refinement at work: loops repaired on rings grown about a tube's
   * corner, merges that needed new points, and loops triangulated again so as not to cross another
   * loop of their cube before a subdivision (docs/conformity.md). */
  itkGetConstMacro(NumberOfCornerRingRepairs, SizeValueType);
  itkGetConstMacro(NumberOfMergesWithNewPoints, SizeValueType);
  itkGetConstMacro(NumberOfUntangledLoops, SizeValueType);
  /** Points that subdivisions added and took back again (rules weighed and not kept, subdivisions
   * that failed): the work the subdivisions threw away. */
  itkGetConstMacro(NumberOfSubdivisionPointsTakenBack, SizeValueType);
  /** C-edges split at their midpoint (the refinement's first strategy). */
  itkGetConstMacro(NumberOfEdgeSplits, SizeValueType);
  itkGetConstMacro(NumberOfNonConformingLoops, SizeValueType);
  itkGetConstMacro(NumberOfDelaunayFacets, SizeValueType);
  /** Conforming mode, seconds: the whole conforming step (the triangulation, the loops on it and
   * the Steiner refinement), and two parts of it: the triangulation with its facet index, and the
   * refinement. */
  itkGetConstMacro(ConformingSeconds, double);
  itkGetConstMacro(TriangulationSeconds, double);
  itkGetConstMacro(RefinementSeconds, double);
  /** The old name of GetConformingSeconds: it timed the whole conforming step, not the
   * triangulation alone. */
  [[deprecated("use GetConformingSeconds")]] double GetDelaunaySeconds() const { return m_ConformingSeconds; }
  /** Conforming mode: the Delaunay triangulation of the output points, in physical coordinates:
   * its vertex i is output point i, the same doubles. The volume and skeleton stages take it. */
  std::shared_ptr<const dciso::DelaunayTriangulation> GetDelaunayTriangulation() const
  {
    return m_DelaunayTriangulation;
  }

protected:
  DelaunayConformingIsoSurfaceFilter();
  ~DelaunayConformingIsoSurfaceFilter() override = default;

  void GenerateData() override;

  void PrintSelf(std::ostream & os, Indent indent) const override;

private:
  double m_Level{ 0.0 };
  ConnectednessPairType m_ConnectednessPair{ ConnectednessPairType::Pair6_18 };
  TriangulationModeType m_TriangulationMode{ TriangulationModeType::Conforming };
  bool m_SelectLabel{ false };
  double m_Label{ 1.0 };
  SizeValueType m_NumberOfSurfaceCubes{ 0 };
  SizeValueType m_NumberOfTubes{ 0 };
  SizeValueType m_NumberOfTieTriangles{ 0 };
  SizeValueType m_NumberOfTriangulationFailures{ 0 };
  SizeValueType m_NumberOfConformingLoops{ 0 };
  SizeValueType m_NumberOfNonConformingLoops{ 0 };
  SizeValueType m_NumberOfSteinerPoints{ 0 };
  SizeValueType m_NumberOfMergedPatches{ 0 };
  SizeValueType m_NumberOfSubdividedPatches{ 0 };
  SizeValueType m_NumberOfCornerRingRepairs{ 0 };
  SizeValueType m_NumberOfMergesWithNewPoints{ 0 };
  SizeValueType m_NumberOfUntangledLoops{ 0 };
  SizeValueType m_NumberOfSubdivisionPointsTakenBack{ 0 };
  SizeValueType m_NumberOfEdgeSplits{ 0 };
  SizeValueType m_NumberOfDelaunayFacets{ 0 };
  double m_ConformingSeconds{ 0.0 };
  double m_TriangulationSeconds{ 0.0 };
  double m_RefinementSeconds{ 0.0 };
  std::shared_ptr<const dciso::DelaunayTriangulation> m_DelaunayTriangulation;
};
} // namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkDelaunayConformingIsoSurfaceFilter.hxx"
#endif

#include <itkImage.h>

namespace itk
{
// Compiled once in the library for the supported pixel types.
extern template class DelaunayConformingIsoSurfaceFilter<Image<unsigned char, 3>>;
extern template class DelaunayConformingIsoSurfaceFilter<Image<short, 3>>;
extern template class DelaunayConformingIsoSurfaceFilter<Image<unsigned short, 3>>;
extern template class DelaunayConformingIsoSurfaceFilter<Image<float, 3>>;
extern template class DelaunayConformingIsoSurfaceFilter<Image<double, 3>>;
} // namespace itk

#endif
