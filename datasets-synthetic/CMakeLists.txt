dciso_add_module(NAME DcisoSyntheticDatasets
  SOURCES src/dcisoImplicitShapes.cxx src/dcisoMedialAxis.cxx src/dcisoPhantomRendering.cxx src/itkImplicitShapeImageSource.cxx
  DEPENDS DcisoCommon ${ITK_LIBRARIES} nlohmann_json::nlohmann_json)
dciso_add_test(NAME DcisoSyntheticDatasetsTests SOURCES test/dcisoSyntheticDatasetsTest.cxx
  DEPENDS DcisoSyntheticDatasets)
