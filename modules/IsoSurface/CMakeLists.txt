dciso_add_module(NAME DcisoIsoSurface
  SOURCES
    src/dcisoCubeConfigurationTable.cxx
    src/dcisoLoopTriangulation.cxx
    src/dcisoHullCube.cxx
    src/dcisoIsoSurfaceExtractor.cxx
    src/dcisoConformingTriangulation.cxx
    src/dcisoSteinerRefinement.cxx
    src/dcisoRefinementRepair.cxx
    src/dcisoRefinementMerge.cxx
    src/dcisoRefinementSubdivision.cxx
    src/dcisoRefinementPatch.cxx
    src/dcisoRepairCandidates.cxx
    src/dcisoFacetSurfaceSearch.cxx
    src/dcisoSubdividedPatch.cxx
    src/itkDelaunayConformingIsoSurfaceFilter.cxx
  DEPENDS DcisoCommon DcisoDelaunay ${ITK_LIBRARIES}
  PRIVATE_DEPENDS CGAL::CGAL)

# Prints the generated configuration table (docs/cube-configuration-table-*.txt come from it).
add_executable(dciso-print-cube-table tools/PrintCubeConfigurationTable.cxx)
target_link_libraries(dciso-print-cube-table PRIVATE DcisoIsoSurface dciso_warnings)

dciso_add_test(NAME DcisoIsoSurfaceTableTests
  SOURCES test/dcisoCubeConfigurationTableTest.cxx
  DEPENDS DcisoIsoSurface DcisoDigitalTopology DcisoMeshAnalysis CGAL::CGAL)
dciso_add_test(NAME DcisoSubdividedPatchTests
  SOURCES test/dcisoSubdividedPatchTest.cxx
  DEPENDS DcisoIsoSurface)
if(TARGET DcisoSubdividedPatchTests)
  # It tests an internal of the refinement (src/), not installed.
  target_include_directories(DcisoSubdividedPatchTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
if(TARGET DcisoSyntheticDatasets)
dciso_add_test(NAME DcisoIsoSurfaceFilterTests
  SOURCES test/itkDelaunayConformingIsoSurfaceFilterTest.cxx test/dcisoIsoSurfaceTestSupport.cxx
  DEPENDS DcisoIsoSurface DcisoDigitalTopology DcisoMeshAnalysis DcisoSyntheticDatasets)
dciso_add_test(NAME DcisoConformingModeTests
  SOURCES test/dcisoConformingModeTest.cxx test/dcisoIsoSurfaceTestSupport.cxx
  DEPENDS DcisoIsoSurface DcisoDelaunay DcisoMeshAnalysis DcisoSyntheticDatasets)
if(TARGET DcisoConformingModeTests)
  # It tests the facet-surface search, an internal of the refinement (src/), not installed.
  target_include_directories(DcisoConformingModeTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
dciso_add_test(NAME DcisoSurfaceSidednessTests LABELS validation
  SOURCES test/dcisoSurfaceSidednessTest.cxx test/dcisoIsoSurfaceTestSupport.cxx
  DEPENDS DcisoIsoSurface DcisoDelaunay DcisoMeshAnalysis DcisoSyntheticDatasets)
endif()

# Draws docs/figures/c-loops.svg from the table and the triangulation code.
add_executable(dciso-draw-cube-configurations tools/DrawCubeConfigurations.cxx)
target_link_libraries(dciso-draw-cube-configurations PRIVATE DcisoIsoSurface dciso_warnings)
