# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoVolume DESCRIPTION "The inner Delaunay tetrahedra of a Delaunay-conforming surface" DEPENDS DcisoDelaunay ITKMesh TEST_DEPENDS DcisoIsoSurface DcisoSyntheticDatasets)
