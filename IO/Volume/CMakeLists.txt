vtk_module_add_module(vtketf::ETFIOVolume
  CLASSES vtkETFVolumeReader)
