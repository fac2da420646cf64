# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoMeshAnalysis DESCRIPTION "Manifold, orientation, Euler characteristic, area, volume and winding number of triangle meshes")
