set(classes
  vtkETFEditorTextOverlay
  vtkETFHistogramEditorItem
  vtkETFHistogramImageItem)

# Plain C++ helpers (not wrapped, not installed): view mapping, ellipse
# geometry and handle hit-testing, drags, drawing, voxel fractions and EM
# actions, the keyboard shortcuts.
set(private_sources
  vtkETFEditorDrag.cxx
  vtkETFEditorGeometry.cxx
  vtkETFEditorMixtureActions.cxx
  vtkETFEditorMouse.cxx
  vtkETFEditorOverlays.cxx
  vtkETFEditorPainting.cxx
  vtkETFEditorShortcuts.cxx)
set(private_headers
  vtkETFEditorDrag.h
  vtkETFEditorGeometry.h
  vtkETFEditorMixtureActions.h
  vtkETFEditorMouse.h
  vtkETFEditorOverlays.h
  vtkETFEditorPainting.h
  vtkETFEditorShortcuts.h)

vtk_module_add_module(vtketf::ETFInteractionEditor
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(vtketf::ETFInteractionEditor PRIVATE vtketf::Core)
