# The inner Delaunay tetrahedra of a conforming surface (section 4 of the paper): no CGAL here,
# the cells come as flat arrays from the Delaunay module.
dciso_add_module(NAME DcisoVolume
  SOURCES src/dcisoInnerCells.cxx src/itkInnerDelaunayTetrahedraFilter.cxx
  DEPENDS DcisoCommon DcisoDelaunay ${ITK_LIBRARIES})
if(TARGET DcisoSyntheticDatasets)
  dciso_add_test(NAME DcisoVolumeTests SOURCES test/dcisoVolumeTest.cxx
    DEPENDS DcisoVolume DcisoConformity DcisoMeshAnalysis DcisoDigitalTopology DcisoSyntheticDatasets CGAL::CGAL)
endif()
if(TARGET DcisoVolumeTests)
  target_sources(DcisoVolumeTests PRIVATE ${PROJECT_SOURCE_DIR}/modules/Conformity/test/dcisoIsoSurfaceTestSupport.cxx)
  target_include_directories(DcisoVolumeTests PRIVATE ${PROJECT_SOURCE_DIR}/modules/Conformity/test)
endif()
