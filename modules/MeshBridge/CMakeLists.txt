# The bridge between itk::Mesh and VTK: the only module (with the tools) that links VTK.
# Only the VTK modules it uses: ${VTK_LIBRARIES} holds the rendering ones too when the figures are
# built, and an installed dciso would then ask every downstream project for X11 and GLEW.
set(DCISO_MESH_BRIDGE_VTK VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::IOGeometry
    VTK::FiltersGeometry)
dciso_add_module(NAME DcisoMeshBridge SOURCES src/dcisoMeshBridge.cxx src/dcisoMeshFormats.cxx
  DEPENDS DcisoCommon ${ITK_LIBRARIES} ${DCISO_MESH_BRIDGE_VTK})
vtk_module_autoinit(TARGETS DcisoMeshBridge MODULES ${DCISO_MESH_BRIDGE_VTK})
dciso_add_test(NAME DcisoMeshBridgeTests SOURCES test/dcisoMeshBridgeTest.cxx DEPENDS DcisoMeshBridge)
