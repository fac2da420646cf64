cmake_minimum_required(VERSION 3.18)
# C is needed: ITK's HDF5 configuration enables it.
project(dciso VERSION 0.1.0 DESCRIPTION "Delaunay-conforming iso-surfaces, volume meshes and skeletons for ITK"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(DCISO_BUILD_TESTING "Build the unit tests and the validation suite" ON)
option(DCISO_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)

# ITK: only the components we use. UseITK registers the image IO factories listed here.
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta ITKIOGDCM ITKGDCM ITKMesh ITKImageGrid)
include(${ITK_USE_FILE})
find_package(CGAL 5.5 REQUIRED)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)
# The validation report's off-screen renders need VTK's rendering modules, whose Debian config
# names X11::X11 and GLEW::GLEW without finding them (libx11-dev, libglew-dev). Off by default.
option(DCISO_RENDER_FIGURES "Build dciso-render-figures (VTK rendering; libglew-dev, libx11-dev, xvfb)" OFF)
set(DCISO_VTK_RENDERING)
if(DCISO_RENDER_FIGURES)
  find_package(X11 REQUIRED)
  find_package(GLEW REQUIRED)
  set(DCISO_VTK_RENDERING RenderingCore RenderingOpenGL2 RenderingFreeType IOImage InteractionStyle)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel IOXML IOLegacy IOGeometry IOPLY FiltersCore FiltersVerdict ${DCISO_VTK_RENDERING})
find_package(nlohmann_json 3 REQUIRED)

# Warnings on our own code only (dependencies come in as SYSTEM includes). Exported with the
# libraries (a static library names its private links), where it carries no options.
add_library(dciso_warnings INTERFACE)
target_compile_options(dciso_warnings INTERFACE $<BUILD_INTERFACE:-Wall -Wextra>)
include(GNUInstallDirs)
install(TARGETS dciso_warnings EXPORT dcisoTargets)

if(DCISO_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

include(cmake/DcisoModule.cmake)

# One module per stage; dependencies point one way (see docs/architecture.md).
foreach(dir modules/Common modules/MeshAnalysis modules/DigitalTopology modules/Delaunay datasets-synthetic modules/ImageIO
            modules/IsoSurface modules/Conformity modules/Volume modules/Skeleton modules/MeshBridge modules/CommandLine)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(validation)

# The installable package: `cmake --install BUILD --prefix P`, then in another project
# find_package(ITK) and find_package(dciso) with P on CMAKE_PREFIX_PATH (examples/downstream).
include(CMakePackageConfigHelpers)
install(EXPORT dcisoTargets NAMESPACE dciso:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dciso)
configure_package_config_file(cmake/dcisoConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dcisoConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dciso)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dcisoConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dcisoConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/dcisoConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dciso)
if(DCISO_BUILD_TESTING)
  # Installs into a temporary prefix, builds examples/downstream against it, runs it.
  add_test(NAME package.downstream
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/package-test -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/TestDownstreamProject.cmake)
  set_tests_properties(package.downstream PROPERTIES LABELS package TIMEOUT 900)
endif()
if(DCISO_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
