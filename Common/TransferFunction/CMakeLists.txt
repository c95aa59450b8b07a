set(classes
  vtkEllipsoidalGaussianTransferFunction
  vtkETFFeatureSpace)

vtk_module_add_module(vtketf::ETFCommonTransferFunction
  CLASSES ${classes})
vtk_module_link(vtketf::ETFCommonTransferFunction PRIVATE vtketf::Core)
