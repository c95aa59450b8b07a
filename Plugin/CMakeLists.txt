# The ParaView plugin (VTKETF_BUILD_PARAVIEW_PLUGIN=ON; Documentation/paraview.md).
# The project's own vtk.module files are built by paraview_add_plugin against
# ParaView's VTK (9.2 in ParaView 5.11): the same sources as the system-VTK
# build, in a build directory of their own.
# The GUI part (the ETF editor dock panel, Plugin/GUI) needs Qt 5 and ParaView's
# pq* libraries: AUTO builds it when Qt5 Widgets is found (the Qt dev packages,
# ETF_PARAVIEW_GUI=1 bash Scripts/install-paraview.sh); the server plugin,
# pvbatch and the MPI tests never need Qt.
set(VTKETF_PARAVIEW_GUI "AUTO" CACHE STRING "Build the ParaView GUI dock panel (ON, OFF, AUTO: when Qt5 is found)")
set_property(CACHE VTKETF_PARAVIEW_GUI PROPERTY STRINGS AUTO ON OFF)
set(vtketf_paraview_gui OFF)
if (VTKETF_PARAVIEW_GUI STREQUAL "AUTO")
  find_package(Qt5 5.15 QUIET COMPONENTS Widgets)
  set(vtketf_paraview_gui ${Qt5Widgets_FOUND})
elseif (VTKETF_PARAVIEW_GUI)
  set(vtketf_paraview_gui ON)
endif ()
if (vtketf_paraview_gui)
  # A COMPONENTS list naming pq* libraries fails at generate time on
  # hdf5 / LibXml2 / NetCDF targets: the GUI needs the whole package.
  find_package(ParaView 5.11 REQUIRED)
else ()
  find_package(ParaView 5.11 REQUIRED COMPONENTS
    RemotingCore RemotingServerManager RemotingViews VTKExtensionsCore)
endif ()
message(STATUS "vtketf: ParaView GUI panel ${vtketf_paraview_gui}")
set(vtketf_gui_plugin_file)
if (vtketf_paraview_gui)
  set(vtketf_gui_plugin_file "${CMAKE_CURRENT_SOURCE_DIR}/GUI/paraview.plugin")
endif ()
# The module sources include these through VTK's targets; the Volume module's
# shader embedding needs VTK_DIR (ParaView's VTK package directory).
if (NOT DEFINED VTK_DIR)
  set(VTK_DIR "${ParaView_DIR}/vtk")
endif ()

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/ETF/paraview.plugin" ${vtketf_gui_plugin_file}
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
