set(classes
  vtkETFComponentPreviews
  vtkEllipsoidalGaussianVolumeMapper)

# GLSL kept in files and embedded as C strings at build time.
set(shader_files
  shaders/etfLighting.glsl
  shaders/etfSegmentIntegral.glsl
  shaders/etfShadingDec.glsl
  shaders/etfShadingExit.glsl
  shaders/etfShadingInit.glsl
  shaders/etfShadingImpl.glsl
  shaders/etfTerminationDec.glsl)
if (NOT COMMAND vtk_encode_string)
  include("${VTK_DIR}/vtkEncodeString.cmake")
endif ()
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources ${source})
  list(APPEND shader_headers ${header})
endforeach ()

vtk_module_add_module(vtketf::ETFRenderingVolume
  CLASSES ${classes}
  SOURCES
    vtkEllipsoidalGaussianVolumeBlocks.cxx
    vtkEllipsoidalGaussianVolumeFunctions.cxx
    vtkEllipsoidalGaussianVolumeGradientImage.cxx
    vtkEllipsoidalGaussianVolumeGradientSource.cxx
    vtkEllipsoidalGaussianVolumeInput.cxx
    vtkEllipsoidalGaussianVolumeLighting.cxx
    vtkEllipsoidalGaussianVolumeRenderCounter.cxx
    vtkEllipsoidalGaussianVolumeShader.cxx
    vtkEllipsoidalGaussianVolumeSkipping.cxx
    ${shader_sources}
  PRIVATE_HEADERS
    vtkEllipsoidalGaussianVolumeBlocks.h
    vtkEllipsoidalGaussianVolumeFunctions.h
    vtkEllipsoidalGaussianVolumeGradientImage.h
    vtkEllipsoidalGaussianVolumeGradientSource.h
    vtkEllipsoidalGaussianVolumeInput.h
    vtkEllipsoidalGaussianVolumeLighting.h
    vtkEllipsoidalGaussianVolumeRenderCounter.h
    vtkEllipsoidalGaussianVolumeShader.h
    vtkEllipsoidalGaussianVolumeSkipping.h
    ${shader_headers})
vtk_module_link(vtketf::ETFRenderingVolume PRIVATE vtketf::Core)

