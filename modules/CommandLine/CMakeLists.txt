add_executable(dciso
  src/dciso.cxx src/dcisoArguments.cxx src/dcisoProgress.cxx
  src/dcisoPhantomCommand.cxx src/dcisoInfoCommand.cxx src/dcisoSurfaceStage.cxx src/dcisoSurfaceCommand.cxx
  src/dcisoMedialCommands.cxx)
target_include_directories(dciso PRIVATE src)
target_link_libraries(dciso PRIVATE
  DcisoImageIO DcisoConformity DcisoDelaunay DcisoVolume DcisoSkeleton DcisoMeshBridge DcisoMeshAnalysis
  DcisoDigitalTopology DcisoSyntheticDatasets
  nlohmann_json::nlohmann_json dciso_warnings)

dciso_add_test(NAME DcisoCommandLineTests SOURCES test/dcisoCommandLineTest.cxx
  DEPENDS nlohmann_json::nlohmann_json DcisoImageIO)
dciso_add_test(NAME DcisoBadInputTests SOURCES test/dcisoBadInputTest.cxx
  DEPENDS nlohmann_json::nlohmann_json DcisoImageIO)
foreach(test DcisoCommandLineTests DcisoBadInputTests)
  if(TARGET ${test})
    target_compile_definitions(${test} PRIVATE DCISO_EXECUTABLE="$<TARGET_FILE:dciso>")
    add_dependencies(${test} dciso)
  endif()
endforeach()

# The written file, checked from the outside: `dciso surface` under every direction matrix, each
# output read back and triangulated again by dciso-check-written-mesh (CGAL and VTK only).
if(TARGET DcisoSyntheticDatasets)
  dciso_add_test(NAME DcisoWrittenConformityTests SOURCES test/dcisoWrittenConformityTest.cxx
    DEPENDS nlohmann_json::nlohmann_json DcisoImageIO DcisoSyntheticDatasets)
  if(TARGET DcisoWrittenConformityTests)
    target_compile_definitions(DcisoWrittenConformityTests PRIVATE DCISO_EXECUTABLE="$<TARGET_FILE:dciso>"
                                                                   DCISO_CHECKER="$<TARGET_FILE:dciso-check-written-mesh>")
    add_dependencies(DcisoWrittenConformityTests dciso dciso-check-written-mesh)
  endif()
endif()
install(TARGETS dciso RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
