#ifndef dcisoConformingIsoSurface_h
#define dcisoConformingIsoSurface_h

#include "dcisoIsoSurfaceExtractor.h"

namespace dciso
{
/** \brief ExtractIsoSurface with this module's conforming step: in conforming mode, the Delaunay
 * triangulation of every C-vertex, each surface cube's loops triangulated again with its facets,
 * then the Steiner refinement until every triangle is a facet (RefineWithSteinerPoints). The
 * triangulation is handed on in IsoSurfaceMesh::delaunay, with the counts of what the step did. In
 * hull mode it is ExtractIsoSurface. */
template<typename TPixel>
IsoSurfaceMesh ExtractConformingIsoSurface(const TPixel * buffer,
                                           const std::array<std::size_t, 3> & size,
                                           const IsoSurfaceParameters & parameters,
                                           itk::MultiThreaderBase * threader,
                                           itk::ProcessObject * progress);
} // namespace dciso

#endif
