set(classes
  vtkETFFeatureHistogram)

vtk_module_add_module(vtketf::ETFFiltersHistogram
  CLASSES ${classes}
  PRIVATE_HEADERS vtkETFFeatureHistogramSources.h)
# The binning kernel is plain C++ in Core (FeatureHistogram.h).
vtk_module_link(vtketf::ETFFiltersHistogram PRIVATE vtketf::Core)
# The one-pass kernel's row loops (Core/GradientMagnitudeField.h) vectorise
# only when sqrt need not set errno and a compare may run unconditionally;
# nothing here reads errno or the floating-point exception flags, so neither
# option changes a result.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkETFFeatureHistogram.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
endif ()
