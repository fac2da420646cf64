# The skeleton of section 4: the Voronoi dual of the inner Delaunay cells, and its pruning by
# collapses. No CGAL here: the cells come as flat arrays from the Volume module.
dciso_add_module(NAME DcisoSkeleton
  SOURCES src/dcisoVoronoiSkeleton.cxx src/dcisoSkeletonPruning.cxx src/dcisoSkeletonSampling.cxx
          src/dcisoMedialBalls.cxx src/dcisoKeptBalls.cxx src/dcisoThicknessImage.cxx
          src/itkVoronoiSkeletonFilter.cxx
  DEPENDS DcisoCommon DcisoVolume ${ITK_LIBRARIES})
if(TARGET DcisoSyntheticDatasets)
  dciso_add_test(NAME DcisoSkeletonTests SOURCES test/dcisoSkeletonTest.cxx
                 ${PROJECT_SOURCE_DIR}/modules/Conformity/test/dcisoIsoSurfaceTestSupport.cxx
    DEPENDS DcisoSkeleton DcisoVolume DcisoConformity DcisoMeshAnalysis DcisoSyntheticDatasets nlohmann_json::nlohmann_json)
  if(TARGET DcisoSkeletonTests)
    target_include_directories(DcisoSkeletonTests PRIVATE ${PROJECT_SOURCE_DIR}/modules/Conformity/test)
  endif()
endif()
