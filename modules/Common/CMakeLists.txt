dciso_add_module(NAME DcisoCommon
  SOURCES src/dcisoConnectednessPair.cxx src/dcisoAtomicOutput.cxx src/dcisoResourceChecks.cxx src/dcisoLargeArrayAllocator.cxx
          src/dcisoIndexToPhysical.cxx)
dciso_add_test(NAME DcisoCommonTests SOURCES test/dcisoCommonTest.cxx DEPENDS DcisoCommon)
