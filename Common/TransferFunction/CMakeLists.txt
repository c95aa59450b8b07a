set(classes
  vtkEllipsoidalGaussianTransferFunction
  vtkETFEditHistory
  vtkETFFeatureSpace)

# vtkETFSetState.h: plain structs (one ETF, a snapshot of a set) shared by the
# set, its history and the readers; installed, not wrapped.
vtk_module_add_module(vtketf::ETFCommonTransferFunction
  CLASSES ${classes}
  SOURCES vtkETFSetState.cxx
  HEADERS vtkETFSetState.h)
vtk_module_link(vtketf::ETFCommonTransferFunction PRIVATE vtketf::Core)
