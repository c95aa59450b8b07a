# Benchmarks (programs, not tests)

# Histogram and greedy EM timings on the Engine (see BenchmarkFoundation.cxx);
# benchmark_sklearn.py compares the fitted mixtures with scikit-learn.
add_executable(BenchmarkFoundation BenchmarkFoundation.cxx)
target_link_libraries(BenchmarkFoundation PRIVATE
  ETF::Filters etfcore
  VTK::IOImage VTK::ImagingGeneral VTK::ImagingMath VTK::ImagingStatistics VTK::ImagingCore)
