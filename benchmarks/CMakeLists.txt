# One executable: the per-cube rows, the whole surface against its peers, the pipeline, and the
# conforming surface on anisotropic voxels beside isotropic ones.
add_executable(dciso-benchmarks
  dcisoBenchmarkSupport.cxx
  dcisoPerCubeBenchmarks.cxx
  dcisoSurfaceBenchmarks.cxx
  dcisoPipelineBenchmarks.cxx
  dcisoAnisotropicBenchmarks.cxx)
target_link_libraries(dciso-benchmarks PRIVATE
  DcisoConformity DcisoDelaunay DcisoVolume DcisoSkeleton DcisoSyntheticDatasets ${ITK_LIBRARIES} ${VTK_LIBRARIES}
  benchmark::benchmark dciso_warnings)
vtk_module_autoinit(TARGETS dciso-benchmarks MODULES ${VTK_LIBRARIES})
find_package(benchmark REQUIRED)
if(DCISO_BUILD_TESTING)
  # Smoke run: keeps the suite compiling and running (every per-cube row, every method at 64^3);
  # the numbers come from the full run (benchmarks/README.md).
  add_test(NAME benchmarks.smoke
           COMMAND dciso-benchmarks "--benchmark_filter=n:64|PerCube" --benchmark_min_time=0.01)
  set_tests_properties(benchmarks.smoke PROPERTIES LABELS benchmark TIMEOUT 600)
endif()
