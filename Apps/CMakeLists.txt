# etf-explore: the main job (see the README).
add_executable(etf-explore etf-explore.cxx etfHistogramPlot.cxx)
target_link_libraries(etf-explore PRIVATE
  ETF::Filters ETF::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS etf-explore MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
install(TARGETS etf-explore RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
