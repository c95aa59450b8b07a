set(classes
  vtkEllipsoidalGaussianReferenceRenderer)

vtk_module_add_module(vtketf::ETFRenderingReference
  CLASSES ${classes})
vtk_module_link(vtketf::ETFRenderingReference PRIVATE vtketf::Core)
