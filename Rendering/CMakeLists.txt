set(classes
  vtkEllipsoidalGaussianReferenceRenderer
  vtkEllipsoidalGaussianVolumeMapper)

vtk_module_add_module(ETF::Rendering
  CLASSES ${classes})
vtk_module_link(ETF::Rendering PRIVATE etfcore)
