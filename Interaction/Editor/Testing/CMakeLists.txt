# Read only by ParaView's plugin build (Plugin/, VTKETF_BUILD_PARAVIEW_PLUGIN):
# its vtk_module_build adds every module's Testing/ folder. This module's
# tests are added by the top-level CMakeLists.txt (Testing/Cxx, Testing/Python)
# in the system-VTK build only.
