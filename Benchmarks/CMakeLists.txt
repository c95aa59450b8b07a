# Benchmarks (programs, not tests)

# Histogram and greedy EM timings on the Engine (see BenchmarkFoundation.cxx);
# benchmark_sklearn.py compares the fitted mixtures with scikit-learn.
add_executable(BenchmarkFoundation BenchmarkFoundation.cxx HistogramBenchmark.cxx HistogramBenchmark.h)
# The same options as the filter for the kernel it times (Filters/Histogram/CMakeLists.txt).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(HistogramBenchmark.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
endif ()
target_link_libraries(BenchmarkFoundation PRIVATE
  vtketf::ETFFiltersHistogram vtketf::ETFFiltersMixture vtketf::Core
  VTK::IOImage VTK::ImagingGeneral VTK::ImagingMath VTK::ImagingStatistics VTK::ImagingCore)

# Rendering: error vs frame time against the CPU reference (BenchmarkRendering.cxx);
# plot_rendering.py draws the curves. Needs an X display (xvfb-run).
add_executable(BenchmarkRendering BenchmarkRendering.cxx)
target_link_libraries(BenchmarkRendering PRIVATE
  vtketf::ETFFiltersMixture vtketf::ETFRenderingVolume vtketf::ETFRenderingReference vtketf::ETFIOJSON
  vtketf::Core
  VTK::IOImage VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2)
# The image comparison shared with the tests.
target_include_directories(BenchmarkRendering PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
vtk_module_autoinit(TARGETS BenchmarkRendering MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
