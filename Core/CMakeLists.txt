# The maths stands alone: no VTK here, only the standard library and Eigen.
# Exported as vtketf::Core; its headers are installed beside the VTK modules'
# (the VTK classes' private parts include them).
set(core_sources
  AdaptiveSegmentIntegral.cxx
  BoxBound.cxx
  EllipseAlgebra.cxx
  ExpectationMaximization.cxx
  FeatureHistogram.cxx
  GaussianMixture.cxx
  GaussianWhitening.cxx
  GreedyMixtureFitter.cxx
  OpacitySuggestion.cxx
  PerceptualColors.cxx
  ReferenceIntegrator.cxx
  SegmentIntegral.cxx)
set(core_headers
  AdaptiveSegmentIntegral.h
  BoxBound.h
  EllipseAlgebra.h
  ExpectationMaximization.h
  FeatureHistogram.h
  FeatureSpace.h
  GaussLegendre.h
  GaussianMixture.h
  GaussianWhitening.h
  GradientMagnitudeField.h
  GreedyMixtureFitter.h
  OpacitySuggestion.h
  PerceptualColors.h
  ReferenceIntegrator.h
  SegmentIntegral.h)
# Shared or static with BUILD_SHARED_LIBS, like the VTK modules that use it.
add_library(vtketfCore ${core_sources} ${core_headers})
add_library(vtketf::Core ALIAS vtketfCore)
set_target_properties(vtketfCore PROPERTIES EXPORT_NAME Core POSITION_INDEPENDENT_CODE ON)
target_include_directories(vtketfCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vtketf>")
target_link_libraries(vtketfCore PUBLIC Eigen3::Eigen)
target_compile_options(vtketfCore PRIVATE -Wall -Wextra)
# In the same export set as the VTK modules: their targets name it in their
# link interface (always in a static build), so find_package(vtketf) must know it.
install(TARGETS vtketfCore EXPORT vtketf
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES ${core_headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtketf")
