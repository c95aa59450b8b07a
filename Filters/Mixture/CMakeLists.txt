set(classes
  vtkGMMHistogramFilter)

vtk_module_add_module(vtketf::ETFFiltersMixture
  CLASSES ${classes}
  SOURCES etfHistogramStage.cxx etfMixtureFit.cxx
  PRIVATE_HEADERS etfHistogramStage.h etfMixtureFit.h)
vtk_module_link(vtketf::ETFFiltersMixture PRIVATE vtketf::Core)
