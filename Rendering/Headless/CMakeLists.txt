set(classes
  vtkEGLHeadlessRenderWindow)

vtk_module_add_module(vtketf::ETFRenderingHeadless
  CLASSES ${classes})
vtk_module_link(vtketf::ETFRenderingHeadless PRIVATE OpenGL::EGL)
vtk_module_definitions(vtketf::ETFRenderingHeadless PRIVATE ETF_HAVE_EGL=1)
