# The client-only GUI part (VTKETF_PARAVIEW_GUI): the ETF editor dock panel.
# It links the editor and JSON modules that the server plugin
# (EllipsoidalGaussianTransferFunctions, built first) builds; load that one
# too (the panel reads the filter's and representation's proxies).
set(CMAKE_AUTOMOC ON)
paraview_plugin_add_dock_window(
  CLASS_NAME pqETFEditorDock
  DOCK_AREA Right
  INTERFACES dock_interfaces
  SOURCES dock_sources)

paraview_add_plugin(EllipsoidalGaussianTransferFunctionsGUI
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  UI_INTERFACES ${dock_interfaces}
  SOURCES pqETFEditorDock.cxx pqETFEditorDock.h ${dock_sources}
  XML_DOCUMENTATION OFF)
target_link_libraries(EllipsoidalGaussianTransferFunctionsGUI
  PRIVATE
    ParaView::pqApplicationComponents
    ParaView::pqCore
    ParaView::RemotingServerManager
    VTK::GUISupportQt
    VTK::ViewsContext2D
    VTK::RenderingContext2D
    VTK::RenderingContextOpenGL2
    VTK::IOImage
    vtketf::ETFInteractionEditor
    vtketf::ETFIOJSON
    vtketf::ETFCommonTransferFunction
    vtketf::ETFFiltersMixture)
