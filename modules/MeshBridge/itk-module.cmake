# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoMeshBridge DESCRIPTION "itk" DEPENDS :Mesh to and from VTK, mesh file formats:DcisoCommon ITKMesh)
