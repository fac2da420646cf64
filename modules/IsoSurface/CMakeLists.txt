# The iso-surface of section 3 of the paper: the cube configuration table, the hull rule and the
# extractor. No Delaunay triangulation here: the conforming mode is the Conformity module's.
dciso_add_module(NAME DcisoIsoSurface
  SOURCES
    src/dcisoCubeConfigurationTable.cxx
    src/dcisoLoopTriangulation.cxx
    src/dcisoHullCube.cxx
    src/dcisoIsoSurfaceExtractor.cxx
  DEPENDS DcisoCommon ${ITK_LIBRARIES}
  PRIVATE_DEPENDS CGAL::CGAL)

# Prints the generated configuration table (docs/cube-configuration-table-*.txt come from it).
add_executable(dciso-print-cube-table tools/PrintCubeConfigurationTable.cxx)
target_link_libraries(dciso-print-cube-table PRIVATE DcisoIsoSurface dciso_warnings)

dciso_add_test(NAME DcisoIsoSurfaceTableTests
  SOURCES test/dcisoCubeConfigurationTableTest.cxx
  DEPENDS DcisoIsoSurface DcisoDigitalTopology DcisoMeshAnalysis CGAL::CGAL)

# Draws docs/figures/c-loops.svg from the table and the triangulation code.
add_executable(dciso-draw-cube-configurations tools/DrawCubeConfigurations.cxx)
target_link_libraries(dciso-draw-cube-configurations PRIVATE DcisoIsoSurface dciso_warnings)
