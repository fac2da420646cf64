# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoSkeleton DESCRIPTION "The Voronoi skeleton of the inner Delaunay cells, and its pruning" DEPENDS DcisoVolume TEST_DEPENDS DcisoIsoSurface DcisoSyntheticDatasets)
