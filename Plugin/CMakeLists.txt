# The ParaView plugin (VTKETF_BUILD_PARAVIEW_PLUGIN=ON; Documentation/paraview.md).
# The project's own vtk.module files are built by paraview_add_plugin against
# ParaView's VTK (9.2 in ParaView 5.11): the same sources as the system-VTK
# build, in a build directory of their own.
find_package(ParaView 5.11 REQUIRED COMPONENTS
  RemotingCore RemotingServerManager RemotingViews VTKExtensionsCore)
# The module sources include these through VTK's targets; the Volume module's
# shader embedding needs VTK_DIR (ParaView's VTK package directory).
if (NOT DEFINED VTK_DIR)
  set(VTK_DIR "${ParaView_DIR}/vtk")
endif ()

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/ETF/paraview.plugin"
  PROVIDES_PLUGINS  vtketf_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS              ${vtketf_plugins}
  AUTOLOAD             ${vtketf_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  TARGET               vtketf_paraview_plugins)

if (VTKETF_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
