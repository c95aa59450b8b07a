set(classes
  vtkEllipsoidalGaussianTransferFunction
  vtkGMMHistogramFilter)

vtk_module_add_module(ETF::Filters
  CLASSES ${classes})
vtk_module_link(ETF::Filters PRIVATE etfcore)
