# Every CGAL 3D triangulation of the toolkit lives here, behind an opaque handle.
dciso_add_module(NAME DcisoDelaunay SOURCES src/dcisoDelaunayTriangulation.cxx src/dcisoDelaunayChanges.cxx src/dcisoDelaunayFacetIndex.cxx
  src/dcisoDelaunayCells.cxx src/dcisoConflictZone.cxx src/dcisoCrossingTriangles.cxx
  DEPENDS DcisoCommon PRIVATE_DEPENDS CGAL::CGAL CGAL::TBB_support)
dciso_add_test(NAME DcisoDelaunayTests SOURCES test/dcisoDelaunayTriangulationTest.cxx DEPENDS DcisoDelaunay)
