set(classes
  vtkGMMHistogramFilter)

vtk_module_add_module(vtketf::ETFFiltersMixture
  CLASSES ${classes})
vtk_module_link(vtketf::ETFFiltersMixture PRIVATE vtketf::Core)
