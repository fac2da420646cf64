find_package(ZLIB REQUIRED) # the NIfTI header checks read .nii.gz headers themselves
dciso_add_module(NAME DcisoImageIO SOURCES src/dcisoImageIO.cxx src/dcisoHeaderChecks.cxx
  DEPENDS DcisoCommon ${ITK_LIBRARIES} PRIVATE_DEPENDS ZLIB::ZLIB)
dciso_add_test(NAME DcisoImageIOTests SOURCES test/dcisoImageIOTest.cxx DEPENDS DcisoImageIO)
