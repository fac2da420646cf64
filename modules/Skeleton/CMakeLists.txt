# The skeleton of section 4: the Voronoi dual of the inner Delaunay cells, and its pruning by
# collapses. No CGAL here: the cells come as flat arrays from the Volume module.
dciso_add_module(NAME DcisoSkeleton
  SOURCES src/dcisoVoronoiSkeleton.cxx src/dcisoSkeletonPruning.cxx src/dcisoSkeletonSampling.cxx
          src/dcisoMedialBalls.cxx src/dcisoKeptBalls.cxx src/dcisoThicknessImage.cxx
          src/itkVoronoiSkeletonFilter.cxx
  DEPENDS DcisoCommon DcisoVolume ${ITK_LIBRARIES})
dciso_add_test(NAME DcisoUnpaintedVoxelsTests SOURCES test/dcisoUnpaintedVoxelsTest.cxx DEPENDS DcisoSkeleton)
if(TARGET DcisoUnpaintedVoxelsTests)
  # It tests an internal of the balls' rasterisation (src/), not installed.
  target_include_directories(DcisoUnpaintedVoxelsTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
if(TARGET DcisoSyntheticDatasets)
  dciso_add_test(NAME DcisoSkeletonTests SOURCES test/dcisoSkeletonTest.cxx
                 ${PROJECT_SOURCE_DIR}/modules/Conformity/test/dcisoIsoSurfaceTestSupport.cxx
    DEPENDS DcisoSkeleton DcisoVolume DcisoConformity DcisoMeshAnalysis DcisoSyntheticDatasets nlohmann_json::nlohmann_json)
  if(TARGET DcisoSkeletonTests)
    target_include_directories(DcisoSkeletonTests PRIVATE ${PROJECT_SOURCE_DIR}/modules/Conformity/test)
  endif()
endif()
