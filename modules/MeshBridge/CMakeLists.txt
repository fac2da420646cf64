# The bridge between itk::Mesh and VTK: the only module (with the tools) that links VTK.
dciso_add_module(NAME DcisoMeshBridge SOURCES src/dcisoMeshBridge.cxx src/dcisoMeshFormats.cxx
  DEPENDS DcisoCommon ${ITK_LIBRARIES} ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS DcisoMeshBridge MODULES ${VTK_LIBRARIES})
dciso_add_test(NAME DcisoMeshBridgeTests SOURCES test/dcisoMeshBridgeTest.cxx DEPENDS DcisoMeshBridge)
