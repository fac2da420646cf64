# A project of its own that uses an installed dciso: read a NIfTI (or NRRD, MetaImage) image, run
# the conforming iso-surface filter, write the mesh.
#   cmake -S examples/downstream -B build-example -DCMAKE_PREFIX_PATH=<dciso's install prefix>
#   cmake --build build-example && build-example/extract-surface image.nii.gz 100 surface.vtp
cmake_minimum_required(VERSION 3.18)
project(dciso_downstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta ITKIOGDCM ITKGDCM ITKMesh ITKImageGrid)
include(${ITK_USE_FILE})
find_package(dciso 0.1 REQUIRED)

add_executable(extract-surface extract_surface.cxx)
target_link_libraries(extract-surface PRIVATE dciso::Conformity dciso::ImageIO dciso::MeshBridge)
