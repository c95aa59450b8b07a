set(classes
  vtkPETFFeatureHistogram
  vtkPGMMHistogramFilter)

vtk_module_add_module(vtketf::ETFFiltersParallel
  CLASSES ${classes})
