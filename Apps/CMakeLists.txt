# etf-explore: the main job (see the README).
add_executable(etf-explore etf-explore.cxx etfContactSheet.cxx etfHistogramPlot.cxx)
target_link_libraries(etf-explore PRIVATE
  vtketf::ETFFiltersMixture vtketf::ETFRenderingVolume vtketf::ETFIOJSON
  vtketf::ETFIOVolume vtketf::ETFInteractionExplorer
  VTK::CommonCore VTK::RenderingUI VTK::RenderingContextOpenGL2 VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle)
if (TARGET vtketf::ETFRenderingHeadless)
  # Renders without X through EGL when there is no display.
  target_link_libraries(etf-explore PRIVATE vtketf::ETFRenderingHeadless)
  target_compile_definitions(etf-explore PRIVATE VTKETF_HAVE_HEADLESS=1)
endif ()
vtk_module_autoinit(TARGETS etf-explore MODULES
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle
  VTK::RenderingContextOpenGL2)
install(TARGETS etf-explore RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
