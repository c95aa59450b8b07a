# etf-explore: the main job (see the README).
add_executable(etf-explore etf-explore.cxx etfHistogramPlot.cxx)
target_link_libraries(etf-explore PRIVATE
  ETF::Filters ETF::Rendering VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
install(TARGETS etf-explore RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
