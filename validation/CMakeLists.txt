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
