set(classes
  vtkEGLHeadlessRenderWindow)

vtk_module_add_module(vtketf::ETFRenderingHeadless
  CLASSES ${classes})
# Only this module links libEGL (the top level builds it only when
# OpenGL::EGL exists); the mapper library does not.
vtk_module_link(vtketf::ETFRenderingHeadless PRIVATE OpenGL::EGL)
