set(classes
  vtkEllipsoidalGaussianTransferFunction
  vtkETFEditHistory
  vtkETFFeatureSpace)

# vtkETFSetState.h: plain structs (one ETF with its algebra and validation, a
# snapshot of a set) shared by the set, its history and the readers; installed,
# not wrapped. vtkETFSetStorage.h: the set's storage and commit path (private).
vtk_module_add_module(vtketf::ETFCommonTransferFunction
  CLASSES ${classes}
  SOURCES vtkETFSetState.cxx vtkETFSetStorage.cxx
  HEADERS vtkETFSetState.h
  PRIVATE_HEADERS vtkETFSetStorage.h)
vtk_module_link(vtketf::ETFCommonTransferFunction PRIVATE vtketf::Core)
