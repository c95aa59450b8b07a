# The modules are the project's own (one vtk.module per folder); Plugin/Server
# adds the ParaView-facing classes (representation, filter proxy class).
set(vtketf_plugin_module_dirs
  Common/TransferFunction
  IO/JSON
  Filters/Histogram
  Filters/Mixture
  Filters/Parallel
  Rendering/Volume
  Interaction/Editor
  Plugin/Server)
set(vtketf_plugin_module_files)
foreach (dir IN LISTS vtketf_plugin_module_dirs)
  list(APPEND vtketf_plugin_module_files "${PROJECT_SOURCE_DIR}/${dir}/vtk.module")
endforeach ()

paraview_add_plugin(EllipsoidalGaussianTransferFunctions
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES
    vtketf::ETFCommonTransferFunction
    vtketf::ETFIOJSON
    vtketf::ETFFiltersHistogram
    vtketf::ETFFiltersMixture
    vtketf::ETFFiltersParallel
    vtketf::ETFRenderingVolume
    vtketf::ETFInteractionEditor
    vtketf::ETFParaViewServer
  MODULE_FILES ${vtketf_plugin_module_files}
  SERVER_MANAGER_XML
    GaussianMixtureHistogram.xml
    EllipsoidalGaussianVolumeRepresentation.xml
  # ON needs Qt's xmlpatterns, which is not installed.
  XML_DOCUMENTATION OFF)
