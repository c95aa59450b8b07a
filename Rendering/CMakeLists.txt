set(classes
  vtkEGLHeadlessRenderWindow
  vtkEllipsoidalGaussianReferenceRenderer
  vtkEllipsoidalGaussianVolumeMapper)

vtk_module_add_module(ETF::Rendering
  CLASSES ${classes})
vtk_module_link(ETF::Rendering PRIVATE etfcore)

# Headless rendering without X (vtkEGLHeadlessRenderWindow): EGL when found.
find_package(OpenGL COMPONENTS EGL)
if (TARGET OpenGL::EGL)
  vtk_module_link(ETF::Rendering PRIVATE OpenGL::EGL)
  vtk_module_definitions(ETF::Rendering PRIVATE ETF_HAVE_EGL=1)
endif ()
