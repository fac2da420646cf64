# The validation suite: results against marching cubes on analytic phantoms.

# What the programs below share: the surface peers (VTK's marching cubes and flying edges, ITK's
# BinaryMask3DMeshSource) on the toolkit's voxels, the cases, and the two skeletons compared.
add_library(DcisoValidationSupport STATIC dcisoValidationPeers.cxx dcisoValidationCases.cxx dcisoValidationSkeletons.cxx)
target_include_directories(DcisoValidationSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The voxel-thinning peer runs this script from the source tree (it needs Debian's python3-skimage).
target_compile_definitions(DcisoValidationSupport
  PRIVATE DCISO_THINNING_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/thin_voxels.py")
target_link_libraries(DcisoValidationSupport
  PUBLIC DcisoConformity DcisoDelaunay DcisoVolume DcisoSkeleton DcisoMeshAnalysis DcisoSyntheticDatasets
         ${ITK_LIBRARIES} ${VTK_LIBRARIES}
  PRIVATE dciso_warnings)
add_executable(dciso-validate-conformity dcisoValidateConformity.cxx)
target_link_libraries(dciso-validate-conformity PRIVATE
  DcisoConformity DcisoDelaunay DcisoSyntheticDatasets DcisoMeshAnalysis DcisoValidationSupport dciso_warnings)
vtk_module_autoinit(TARGETS dciso-validate-conformity MODULES ${VTK_LIBRARIES})
if(DCISO_BUILD_TESTING)
  # A small run keeps it working; docs/conformity.md comes from the full one (see validation/README.md).
  add_test(NAME validation.conformity.small COMMAND dciso-validate-conformity --scale 0.5)
  set_tests_properties(validation.conformity.small PROPERTIES LABELS validation TIMEOUT 900)
endif()

# Every surface case against its analytic truth, through the toolkit and its peers (marching
# cubes, flying edges, ITK's BinaryMask3DMeshSource): docs/validation/REPORT.md.
add_executable(dciso-validate-surfaces dcisoValidateSurfaces.cxx)
target_link_libraries(dciso-validate-surfaces PRIVATE
  DcisoConformity DcisoDelaunay DcisoDigitalTopology DcisoSyntheticDatasets DcisoMeshAnalysis DcisoValidationSupport
  dciso_warnings)
vtk_module_autoinit(TARGETS dciso-validate-surfaces MODULES ${VTK_LIBRARIES})
if(DCISO_BUILD_TESTING)
  # The checks at 24 voxels across (every case, all pairs, both modes; about a minute).
  add_test(NAME validation.surfaces.small COMMAND dciso-validate-surfaces --resolutions 24 --check)
  set_tests_properties(validation.surfaces.small PROPERTIES LABELS validation TIMEOUT 900)
endif()

# The independent check of a written surface: CGAL's or VTK's reader, a fresh CGAL triangulation,
# is_facet on every triangle. It links none of the toolkit's modules.
add_executable(dciso-check-written-mesh dcisoCheckWrittenMesh.cxx)
target_link_libraries(dciso-check-written-mesh PRIVATE CGAL::CGAL ${VTK_LIBRARIES} dciso_warnings)
vtk_module_autoinit(TARGETS dciso-check-written-mesh MODULES ${VTK_LIBRARIES})

# The skeleton against the analytic medial sheet of an ellipsoid, as the resolution grows.
add_executable(dciso-validate-skeleton dcisoValidateSkeleton.cxx)
target_link_libraries(dciso-validate-skeleton PRIVATE
  DcisoConformity DcisoVolume DcisoSkeleton DcisoDelaunay DcisoSyntheticDatasets DcisoValidationSupport dciso_warnings)
vtk_module_autoinit(TARGETS dciso-validate-skeleton MODULES ${VTK_LIBRARIES})
if(DCISO_BUILD_TESTING)
  # The convergence goals at 24, 48 and 96 voxels across (about 5 s); docs/skeleton.md has 192.
  add_test(NAME validation.skeleton.ellipsoid COMMAND dciso-validate-skeleton --check --resolutions 24,48,96)
  add_test(NAME validation.skeleton.prolate
           COMMAND dciso-validate-skeleton --check --resolutions 24,48,96 --semi-axes 12,6,6)
  # The toolkit's skeleton has the solid's Euler characteristic on the torus, the double torus, the
  # bone phantoms and noise (the VMTK-style peer does not on bone and noise; about 15 s).
  add_test(NAME validation.skeleton.homotopy COMMAND dciso-validate-skeleton --homotopy)
  set_tests_properties(validation.skeleton.ellipsoid validation.skeleton.prolate validation.skeleton.homotopy
                       PROPERTIES LABELS validation TIMEOUT 600)
  # The voxel-thinning peer is optional (Debian's python3-skimage). Without scikit-image it must
  # say what to install: python3 -S does not see Debian's packages, so it stands for a machine
  # without them.
  add_test(NAME validation.skeleton.thinning-missing
           COMMAND ${CMAKE_COMMAND} -E env "DCISO_PYTHON=/usr/bin/python3 -S"
                   $<TARGET_FILE:dciso-validate-skeleton> --method voxel-thinning --resolutions 24)
  set_tests_properties(validation.skeleton.thinning-missing PROPERTIES LABELS validation
                       PASS_REGULAR_EXPRESSION "not available: install Debian's python3-skimage")
  execute_process(COMMAND /usr/bin/python3 -c "import skimage" RESULT_VARIABLE dciso_no_skimage OUTPUT_QUIET
                  ERROR_QUIET)
  if(dciso_no_skimage EQUAL 0)
    add_test(NAME validation.skeleton.thinning COMMAND dciso-validate-skeleton --method voxel-thinning
                                                       --resolutions 24,48 --check)
    set_tests_properties(validation.skeleton.thinning PROPERTIES LABELS validation TIMEOUT 600)
  endif()
endif()

# The local thickness of a slab, a cylinder and a sphere against their analytic thickness.
add_executable(dciso-validate-thickness dcisoValidateThickness.cxx)
target_link_libraries(dciso-validate-thickness PRIVATE DcisoValidationSupport dciso_warnings)
vtk_module_autoinit(TARGETS dciso-validate-thickness MODULES ${VTK_LIBRARIES})

# Off-screen renders of real output for the report (needs a display: xvfb-run); with
# -DDCISO_RENDER_FIGURES=ON (see the top-level CMakeLists.txt).
if(DCISO_RENDER_FIGURES)
  add_executable(dciso-render-figures dcisoRenderFigures.cxx)
  target_link_libraries(dciso-render-figures PRIVATE DcisoValidationSupport VTK::RenderingCore VTK::RenderingOpenGL2
                                                     VTK::RenderingFreeType VTK::IOImage VTK::InteractionStyle dciso_warnings)
  vtk_module_autoinit(TARGETS dciso-render-figures MODULES VTK::RenderingCore VTK::RenderingOpenGL2
                      VTK::RenderingFreeType VTK::IOImage
                      VTK::InteractionStyle)
endif()
