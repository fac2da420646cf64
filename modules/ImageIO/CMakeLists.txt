dciso_add_module(NAME DcisoImageIO SOURCES src/dcisoImageIO.cxx DEPENDS DcisoCommon ${ITK_LIBRARIES})
dciso_add_test(NAME DcisoImageIOTests SOURCES test/dcisoImageIOTest.cxx DEPENDS DcisoImageIO)
