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
  CommonCore CommonDataModel IOXML IOLegacy IOGeometry IOPLY FiltersCore ${DCISO_VTK_RENDERING})
find_package(nlohmann_json 3 REQUIRED)

# Warnings on our own code only (dependencies come in as SYSTEM includes).
add_library(dciso_warnings INTERFACE)
target_compile_options(dciso_warnings INTERFACE -Wall -Wextra)

if(DCISO_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

include(cmake/DcisoModule.cmake)

# One module per stage; dependencies point one way (see docs/architecture.md).
foreach(dir modules/Common modules/MeshAnalysis modules/DigitalTopology modules/Delaunay datasets-synthetic modules/ImageIO
            modules/IsoSurface modules/Volume modules/Skeleton modules/MeshBridge modules/CommandLine)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(validation)
if(DCISO_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
