# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoDelaunay DESCRIPTION "Delaunay triangulation of the surface vertices and conformity measure" DEPENDS DcisoCommon)
