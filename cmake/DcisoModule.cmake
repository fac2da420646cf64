# dciso_add_module(NAME <target> SOURCES ... DEPENDS ...)
# A module is a library with include/ (public headers) and src/ (implementation).
# Installed as dciso::<name without the Dciso prefix> (DcisoIsoSurface -> dciso::IsoSurface), its
# public headers into include/dciso (see the root CMakeLists.txt and cmake/dcisoConfig.cmake.in).
function(dciso_add_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(${M_NAME} ${M_SOURCES})
  target_include_directories(${M_NAME} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/dciso>)
  target_link_libraries(${M_NAME} PUBLIC ${M_DEPENDS} PRIVATE dciso_warnings ${M_PRIVATE_DEPENDS})
  string(REGEX REPLACE "^Dciso" "" export_name ${M_NAME})
  set_target_properties(${M_NAME} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
  install(TARGETS ${M_NAME} EXPORT dcisoTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dciso)
  endif()
endfunction()

# dciso_add_test(NAME <exe> SOURCES ... DEPENDS ... [LABELS ...])
function(dciso_add_test)
  if(NOT DCISO_BUILD_TESTING)
    return()
  endif()
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_DEPENDS} GTest::gtest GTest::gtest_main dciso_warnings)
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
