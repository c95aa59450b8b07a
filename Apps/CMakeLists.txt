# etf-explore: the main job (see the README).
add_executable(etf-explore etf-explore.cxx etfContactSheet.cxx etfHistogramPlot.cxx)
target_link_libraries(etf-explore PRIVATE
  vtketf::ETFFiltersMixture vtketf::ETFRenderingVolume vtketf::ETFIOJSON
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle)
if (TARGET vtketf::ETFRenderingHeadless)
  # Renders without X through EGL when there is no display.
  target_link_libraries(etf-explore PRIVATE vtketf::ETFRenderingHeadless)
  target_compile_definitions(etf-explore PRIVATE VTKETF_HAVE_HEADLESS=1)
endif ()
vtk_module_autoinit(TARGETS etf-explore MODULES
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
install(TARGETS etf-explore RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
