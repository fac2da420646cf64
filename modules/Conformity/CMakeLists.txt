# The conforming mode: the C-loops triangulated with facets of the Delaunay triangulation of the
# C-vertices, and the Steiner refinement until every triangle is a facet. It sits on the
# IsoSurface module (the paper's extraction) and the Delaunay module; the ITK filter sits here,
# on top of both.
dciso_add_module(NAME DcisoConformity
  SOURCES
    src/dcisoConformingIsoSurface.cxx
    src/dcisoConformingTriangulation.cxx
    src/dcisoSteinerRefinement.cxx
    src/dcisoRefinementRepair.cxx
    src/dcisoRefinementMerge.cxx
    src/dcisoRefinementSubdivision.cxx
    src/dcisoRefinement.cxx
    src/dcisoRefinementUntangle.cxx
    src/dcisoRefinementPatch.cxx
    src/dcisoRepairCandidates.cxx
    src/dcisoFacetSurfaceSearch.cxx
    src/dcisoSubdividedPatch.cxx
    src/itkDelaunayConformingIsoSurfaceFilter.cxx
  DEPENDS DcisoCommon DcisoIsoSurface DcisoDelaunay ${ITK_LIBRARIES}
  PRIVATE_DEPENDS CGAL::CGAL)

dciso_add_test(NAME DcisoSubdividedPatchTests
  SOURCES test/dcisoSubdividedPatchTest.cxx
  DEPENDS DcisoConformity)
if(TARGET DcisoSubdividedPatchTests)
  # It tests an internal of the refinement (src/), not installed.
  target_include_directories(DcisoSubdividedPatchTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
if(TARGET DcisoSyntheticDatasets)
dciso_add_test(NAME DcisoIsoSurfaceFilterTests
  SOURCES test/itkDelaunayConformingIsoSurfaceFilterTest.cxx test/dcisoIsoSurfaceTestSupport.cxx
  DEPENDS DcisoConformity DcisoDigitalTopology DcisoMeshAnalysis DcisoSyntheticDatasets)
dciso_add_test(NAME DcisoConformingModeTests
  SOURCES test/dcisoConformingModeTest.cxx test/dcisoIsoSurfaceTestSupport.cxx
  DEPENDS DcisoConformity DcisoDelaunay DcisoMeshAnalysis DcisoSyntheticDatasets)
if(TARGET DcisoConformingModeTests)
  # It tests the facet-surface search, an internal of the refinement (src/), not installed.
  target_include_directories(DcisoConformingModeTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
dciso_add_test(NAME DcisoSurfaceSidednessTests LABELS validation
  SOURCES test/dcisoSurfaceSidednessTest.cxx test/dcisoIsoSurfaceTestSupport.cxx
  DEPENDS DcisoConformity DcisoDelaunay DcisoMeshAnalysis DcisoSyntheticDatasets)
endif()
