# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoIsoSurface DESCRIPTION "The Attali-Lachaud iso-surface filter, hull and conforming modes" DEPENDS DcisoCommon DcisoDelaunay ITKCommon ITKMesh)
