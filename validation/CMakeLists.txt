# The validation suite: results against marching cubes on analytic phantoms.
add_executable(dciso-validate-conformity dcisoValidateConformity.cxx)
target_link_libraries(dciso-validate-conformity PRIVATE
  DcisoIsoSurface DcisoDelaunay DcisoSyntheticDatasets DcisoMeshAnalysis ${VTK_LIBRARIES} dciso_warnings)
vtk_module_autoinit(TARGETS dciso-validate-conformity MODULES ${VTK_LIBRARIES})
if(DCISO_BUILD_TESTING)
  # A small run keeps it working; docs/conformity.md comes from the full one (see validation/README.md).
  add_test(NAME validation.conformity.small COMMAND dciso-validate-conformity --scale 0.5)
  set_tests_properties(validation.conformity.small PROPERTIES LABELS validation TIMEOUT 900)
endif()

# The independent check of a written surface: CGAL's or VTK's reader, a fresh CGAL triangulation,
# is_facet on every triangle. It links none of the toolkit's modules.
add_executable(dciso-check-written-mesh dcisoCheckWrittenMesh.cxx)
target_link_libraries(dciso-check-written-mesh PRIVATE CGAL::CGAL ${VTK_LIBRARIES} dciso_warnings)
vtk_module_autoinit(TARGETS dciso-check-written-mesh MODULES ${VTK_LIBRARIES})
