add_executable(dciso-benchmarks dcisoIsoSurfaceBenchmark.cxx)
target_link_libraries(dciso-benchmarks PRIVATE
  DcisoIsoSurface DcisoDelaunay DcisoVolume DcisoSkeleton DcisoSyntheticDatasets ${VTK_LIBRARIES} benchmark::benchmark
  dciso_warnings)
vtk_module_autoinit(TARGETS dciso-benchmarks MODULES ${VTK_LIBRARIES})
find_package(benchmark REQUIRED)
if(DCISO_BUILD_TESTING)
  # Smoke run: keeps the suite compiling and running; the numbers come from the full run.
  add_test(NAME benchmarks.smoke
           COMMAND dciso-benchmarks --benchmark_filter=n:64 --benchmark_min_time=0.01)
  set_tests_properties(benchmarks.smoke PROPERTIES LABELS benchmark TIMEOUT 600)
endif()
