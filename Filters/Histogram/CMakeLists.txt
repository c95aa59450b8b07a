set(classes
  vtkETFFeatureHistogram)

vtk_module_add_module(vtketf::ETFFiltersHistogram
  CLASSES ${classes})
# The binning kernel is plain C++ in Core (FeatureHistogram.h).
vtk_module_link(vtketf::ETFFiltersHistogram PRIVATE vtketf::Core)
