set(classes
  vtkETFExplorer
  vtkETFExplorerInteractorStyle
  vtkETFInteractiveSampling
  vtkETFPreviewStrip)

vtk_module_add_module(vtketf::ETFInteractionExplorer
  CLASSES ${classes})
