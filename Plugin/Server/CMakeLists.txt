set(classes
  vtkEllipsoidalGaussianVolumeRepresentation
  vtkPVGMMHistogramFilter)

vtk_module_add_module(vtketf::ETFParaViewServer
  CLASSES ${classes})
