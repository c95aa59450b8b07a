# The maths stands alone: no VTK here, only the standard library and Eigen.
add_library(etfcore STATIC
  BoxBound.cxx
  EllipseAlgebra.cxx
  ExpectationMaximization.cxx
  GaussianMixture.cxx
  GreedyMixtureFitter.cxx
  PerceptualColors.cxx
  ReferenceIntegrator.cxx
  SegmentIntegral.cxx)
target_include_directories(etfcore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(etfcore PUBLIC Eigen3::Eigen)
target_compile_options(etfcore PRIVATE -Wall -Wextra)
