#ifndef dcisoVoronoiSkeleton_h
#define dcisoVoronoiSkeleton_h

#include "dcisoLargeArrayAllocator.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dciso
{
struct InnerCells;

/** \brief The skeleton of section 4 of Attali & Lachaud: the Voronoi dual of the inner Delaunay
 * elements, a 2-complex of vertices, edges and polygons.
 *
 * - Vertices: the circumcentres of the inner cells, with the ball radius. Cells with one
 *   circumsphere (cospherical points, everywhere in binary and integer data) give one vertex.
 * - Edges: dual to the facets between two inner cells with different vertices, one per pair.
 * - Polygons: dual to the Delaunay edges pq whose incident cells are all inner, their vertices in
 *   order around pq; each carries its generating pair (p, q) and two scores, lambda = |pq| (the
 *   lambda-medial axis) and the angle pxq seen from the polygon (the largest over its vertices x:
 *   the theta-medial axis). A polygon whose cells collapse to fewer than 3 vertices is no polygon.
 * - Edges that bound no polygon dangle. Their scores are those of their dual facet pqr: lambda is
 *   the diameter of the smallest ball holding p, q and r, the angle the largest that two of them
 *   make from one of the edge's ends.
 * Its Euler characteristic V - E + F equals the solid's (the surface's divided by 2).
 * The arrays are dciso::LargeArray (huge pages): like std::vector, except that resize() leaves the
 * new elements unset. */
struct VoronoiSkeleton
{
  /** x, y, z per vertex, and its ball radius. */
  LargeArray<double> points;
  LargeArray<double> radii;
  /** Vertex pairs (smaller id first), sorted and distinct. */
  LargeArray<std::array<std::uint32_t, 2>> edges;
  /** Per edge, its generating triple: the corners p, q, r of its dual facet (surface point ids). */
  LargeArray<std::array<std::uint32_t, 3>> edgeGenerators;
  /** The scores. The angles stay empty until measured (see SkeletonAngles). */
  LargeArray<double> edgeLambda, edgeAngle;
  /** Polygon f has the vertices polygonVertices[polygonOffsets[f] .. polygonOffsets[f + 1]). */
  LargeArray<std::uint64_t> polygonOffsets{ 0 };
  LargeArray<std::uint32_t> polygonVertices;
  /** The edge id of each polygon side, parallel to polygonVertices: side k joins vertex k to the
   * next one around the polygon. Filled by IndexPolygonSides. */
  LargeArray<std::uint32_t> polygonSides;
  LargeArray<std::array<std::uint32_t, 2>> polygonGenerators;
  LargeArray<double> polygonLambda, polygonAngle;

  std::size_t NumberOfVertices() const { return radii.size(); }
  std::size_t NumberOfEdges() const { return edges.size(); }
  std::size_t NumberOfPolygons() const { return polygonGenerators.size(); }
  long long EulerCharacteristic() const
  {
    return static_cast<long long>(NumberOfVertices()) - static_cast<long long>(NumberOfEdges()) +
           static_cast<long long>(NumberOfPolygons());
  }
  /** The id of the edge joining vertices a and b (either order), or -1. */
  long long EdgeId(std::uint32_t a, std::uint32_t b) const;
  /** Fills polygonSides from the edges; throws std::logic_error if a side is no edge. */
  void IndexPolygonSides();
  /** Calls f(f, e) for each side of each polygon f, e being the side's edge id (polygonSides). */
  template<typename F>
  void ForEachPolygonSide(F && f) const
  {
    for (std::uint32_t p = 0; p < NumberOfPolygons(); ++p)
    {
      for (std::uint64_t k = polygonOffsets[p]; k < polygonOffsets[p + 1]; ++k)
      {
        f(p, polygonSides[k]);
      }
    }
  }
  /** Are edgeAngle and polygonAngle filled? */
  bool HasAngles() const { return edgeAngle.size() == NumberOfEdges() && polygonAngle.size() == NumberOfPolygons(); }
  /** For each edge: does it bound a polygon? */
  std::vector<char> BoundingEdges() const;
  /** Edges that bound no polygon. */
  std::size_t NumberOfDanglingEdges() const;
};

/** When the skeleton's angles are measured. Only a pruning by angle needs them before it runs.
 * For all the elements they take about 22 % of the skeleton's build (bone 256^3); measured after
 * a lambda pruning, for what it keeps, they cost that share of it: little where it keeps few
 * (bone at 128^3: 4 % of the polygons, 16 % of the edges), as much as before where it keeps most
 * (the benchmark's bone at 256^3: 79 % of the polygons). */
enum class SkeletonAngles
{
  Measured,
  /** Left empty, for MeasureSkeletonAngles once the skeleton is pruned by lambda. */
  Deferred
};

/** The skeleton of the inner cells; `surfacePoints` holds x, y, z per Delaunay vertex (the
 * surface's points, physical). */
VoronoiSkeleton BuildVoronoiSkeleton(const InnerCells & inner,
                                     const double * surfacePoints,
                                     SkeletonAngles angles = SkeletonAngles::Measured);

/** Fills the angles of the edges and polygons from their generators and the same surface points:
 * the values BuildVoronoiSkeleton gives with SkeletonAngles::Measured. */
void MeasureSkeletonAngles(VoronoiSkeleton & skeleton, const double * surfacePoints);

/** What a pruning score measures. */
enum class PruningScore
{
  /** lambda = |pq| in mm (Chazal and Lieutier's lambda-medial axis). */
  Lambda,
  /** The angle pxq in degrees (the theta-medial axis of Attali and Montanvert). */
  Angle
};

/** The default lambda threshold (mm) for images of voxel size h (mm, the largest spacing).
 * Measured on grey ellipsoids
 * (docs/skeleton.md):
 * - below 2 voxels, the circumcentres of flat inner cells, thousands of voxels away, survive;
 * - a threshold proportional to h leaves a fringe beyond the medial sheet's rim of a constant
 *   width in mm (the contact points of a ball there spread over about sqrt(h^2 R / delta)), so
 *   the distance to the sheet would not fall with h; with sqrt(h) it falls like h. */
constexpr double MinimumLambdaInVoxels = 2.0;
/** mm^(1/2): 2 * sqrt(h) is 2 voxels at 1 mm, 4 at 0.25 mm, 5.7 at 0.125 mm. */
constexpr double LambdaRootScale = 2.0;
/** A plate of thickness T has polygons with lambda about T: a threshold above it peels the plate
 * off. So the default is capped at this share of the object's mean local thickness (measured on a
 * bone phantom with 0.58 mm plates at 0.25 mm voxels: the union of the balls of the pruned
 * skeleton agrees with 98 % of its voxels at lambda 0.5 mm, with 35 % at the uncapped 1 mm). On the
 * ellipsoids the cap does not bind. */
constexpr double MeanThicknessShare = 0.5;
/** max(MinimumLambdaInVoxels h, min(LambdaRootScale sqrt(h), MeanThicknessShare meanThickness)). */
double DefaultPruningLambda(double voxelSize, double meanThickness = HUGE_VAL);

struct PruningStatistics
{
  std::size_t removedPolygons{ 0 };
  std::size_t removedEdges{ 0 };
  std::size_t removedVertices{ 0 };
};

/** \brief Pruning by collapses (Attali and Montanvert, the paper's reference [1]).
 *
 * Peels, in order of increasing score, only a polygon that has a free edge (an edge no other
 * polygon bounds) and scores below `threshold`, with that edge; then a dangling edge that has a
 * free end (a vertex no other edge reaches) and scores below `threshold`, with that vertex. Each
 * step is an elementary collapse, so the result keeps the skeleton's homotopy type; thresholding
 * alone would not. Vertices are renumbered, in their order; `keptVertices` (may be null) receives
 * a flag per vertex of `skeleton`, 1 for those kept. By angle it needs the angles measured (else it
 * throws std::logic_error); by lambda it keeps them if they are. */
VoronoiSkeleton PruneSkeleton(const VoronoiSkeleton & skeleton,
                              PruningScore score,
                              double threshold,
                              PruningStatistics * statistics = nullptr,
                              std::vector<std::uint8_t> * keptVertices = nullptr);
/** The same pruning, in the arrays of a skeleton that is not needed afterwards: the same result,
 * without a second skeleton in memory. */
VoronoiSkeleton PruneSkeleton(VoronoiSkeleton && skeleton,
                              PruningScore score,
                              double threshold,
                              PruningStatistics * statistics = nullptr,
                              std::vector<std::uint8_t> * keptVertices = nullptr);
} // namespace dciso

#endif
