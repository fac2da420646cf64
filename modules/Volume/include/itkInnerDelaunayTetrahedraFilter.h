#ifndef itkInnerDelaunayTetrahedraFilter_h
#define itkInnerDelaunayTetrahedraFilter_h

#include "dcisoInnerCells.h"
#include "dcisoMeshTypes.h"

#include <itkMeshToMeshFilter.h>

#include <cstdint>
#include <memory>
#include <vector>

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
 * on the inner side of the surface (each side of every surface facet floods its region without
 * crossing one) are the output, as tetrahedron cells on the surface's points, every one positively oriented
 * (det(p1 - p0, p2 - p0, p3 - p0) > 0). Every surface facet has one inner and one outer cell, and
 * the tetrahedra's volumes add up to the volume the surface encloses.
 *
 * If a surface triangle is not a Delaunay facet, Update throws itk::ExceptionObject naming the
 * count: the inner cells are not defined then, and the filter does not guess.
 *
 * GetInnerCells hands the inner cells on to the skeleton (never triangulate again); the outer
 * ones are counted, never exported (see ClassifyInnerCells). The computation is
 * dciso::ComputeInnerTetrahedra's, on the input's flat arrays, for callers that hold none of ITK's
 * cells.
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

  /** Drop the reference to the triangulation at the update (default off): the triangulation, most
   * of the memory at this stage, is then freed once the cells are classified (or the
   * classification failed) if nothing else holds it. A later update needs SetDelaunayTriangulation
   * again. */
  itkSetMacro(ReleaseDelaunayTriangulation, bool);
  itkGetConstMacro(ReleaseDelaunayTriangulation, bool);
  itkBooleanMacro(ReleaseDelaunayTriangulation);

  /** Build the output's tetrahedron cells (default on). Off, the output mesh has the points and no
   * cells, and the tetrahedra are GetInnerCells' flat arrays only (the counts and GetVolume are
   * the same): for a pipeline that reads or writes those (the skeleton, `dciso run`), as ITK's
   * cells cost about 90 bytes per tetrahedron, against 16 for the flat vertex ids. */
  itkSetMacro(BuildTetrahedronCells, bool);
  itkGetConstMacro(BuildTetrahedronCells, bool);
  itkBooleanMacro(BuildTetrahedronCells);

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
  /** The input's triangles, three point ids each; throws if a cell is not a triangle. */
  static std::vector<std::uint32_t> SurfaceTriangles(const MeshType * input);
  /** The output mesh: the input's points, and the inner cells as tetrahedra if asked for. */
  void MakeOutput(const MeshType * input);

  std::shared_ptr<const dciso::DelaunayTriangulation> m_DelaunayTriangulation;
  bool m_ReleaseDelaunayTriangulation{ false };
  bool m_BuildTetrahedronCells{ true };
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
