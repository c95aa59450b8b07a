set(classes
  vtkETFJSONReader
  vtkETFJSONWriter)

# vtkETFJSONFormat.h: the format name, version and limits both classes share.
vtk_module_add_module(vtketf::ETFIOJSON
  CLASSES ${classes}
  PRIVATE_HEADERS vtkETFJSONFormat.h)
