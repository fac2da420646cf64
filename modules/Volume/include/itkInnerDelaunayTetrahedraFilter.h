#ifndef itkInnerDelaunayTetrahedraFilter_h
#define itkInnerDelaunayTetrahedraFilter_h

#include "dcisoInnerCells.h"
#include "dcisoMeshTypes.h"

#include <itkMeshToMeshFilter.h>

#include <memory>

namespace dciso
{
class DelaunayTriangulation;
}

namespace itk
{
/** \class InnerDelaunayTetrahedraFilter
 * \brief The inner Delaunay tetrahedra of a Delaunay-conforming surface: a volume mesh of the solid.
 *
 * Input: the surface of itk::DelaunayConformingIsoSurfaceFilter and the Delaunay triangulation
 * that filter hands on (SetDelaunayTriangulation; its vertex i is surface point i). The cells
 * reached from the infinite cell without crossing a surface facet are outer; the others are the
 * output, as tetrahedron cells on the surface's points, every one positively oriented
 * (det(p1 - p0, p2 - p0, p3 - p0) > 0). Every surface facet has one inner and one outer cell, and
 * the tetrahedra's volumes add up to the volume the surface encloses.
 *
 * If a surface triangle is not a Delaunay facet, Update throws itk::ExceptionObject naming the
 * count: the inner cells are not defined then, and the filter does not guess.
 *
 * GetInnerCells hands the inner cells on to the skeleton (never triangulate again); the outer
 * ones are dropped once classified (see KeepOnlyInnerCells), and counted.
 *
 * \ingroup DcisoVolume
 */
template<typename TMesh = dciso::SurfaceMesh>
class ITK_TEMPLATE_EXPORT InnerDelaunayTetrahedraFilter : public MeshToMeshFilter<TMesh, TMesh>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(InnerDelaunayTetrahedraFilter);

  using Self = InnerDelaunayTetrahedraFilter;
  using Superclass = MeshToMeshFilter<TMesh, TMesh>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  using MeshType = TMesh;

  itkNewMacro(Self);
  itkTypeMacro(InnerDelaunayTetrahedraFilter, MeshToMeshFilter);

  /** The Delaunay triangulation of the input surface's points (required). */
  void SetDelaunayTriangulation(std::shared_ptr<const dciso::DelaunayTriangulation> delaunay)
  {
    m_DelaunayTriangulation = std::move(delaunay);
    this->Modified();
  }
  std::shared_ptr<const dciso::DelaunayTriangulation> GetDelaunayTriangulation() const
  {
    return m_DelaunayTriangulation;
  }

  /** Drop the reference to the triangulation once the cells are classified (default off): the
   * triangulation, most of the memory at this stage, is then freed before the tetrahedra are built
   * if nothing else holds it. A later update needs SetDelaunayTriangulation again. */
  itkSetMacro(ReleaseDelaunayTriangulation, bool);
  itkGetConstMacro(ReleaseDelaunayTriangulation, bool);
  itkBooleanMacro(ReleaseDelaunayTriangulation);

  /** The classified cells of the last update, for VoronoiSkeletonFilter. */
  std::shared_ptr<const dciso::InnerCells> GetInnerCells() const { return m_InnerCells; }

  itkGetConstMacro(NumberOfInnerTetrahedra, SizeValueType);
  itkGetConstMacro(NumberOfOuterTetrahedra, SizeValueType);
  /** The sum of the inner tetrahedra's volumes (mm^3). */
  itkGetConstMacro(Volume, double);

protected:
  InnerDelaunayTetrahedraFilter() = default;
  ~InnerDelaunayTetrahedraFilter() override = default;

  void GenerateData() override;
  void PrintSelf(std::ostream & os, Indent indent) const override;

private:
  std::shared_ptr<const dciso::DelaunayTriangulation> m_DelaunayTriangulation;
  bool m_ReleaseDelaunayTriangulation{ false };
  std::shared_ptr<const dciso::InnerCells> m_InnerCells;
  SizeValueType m_NumberOfInnerTetrahedra{ 0 };
  SizeValueType m_NumberOfOuterTetrahedra{ 0 };
  double m_Volume{ 0.0 };
};
} // namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkInnerDelaunayTetrahedraFilter.hxx"
#endif

namespace itk
{
extern template class InnerDelaunayTetrahedraFilter<dciso::SurfaceMesh>;
}

#endif
