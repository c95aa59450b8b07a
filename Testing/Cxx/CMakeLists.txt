# Tests of the VTK classes. Every Test*.cxx is one program, run as
#   TestName -D <Data dir> -V <baseline dir> -T <temporary output dir>
# (the vtkTesting conventions); rendering tests need an X display (xvfb-run).
file(GLOB etf_vtk_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach (test_source IN LISTS etf_vtk_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(${test_name} "${test_source}")
  target_link_libraries(${test_name} PRIVATE
    ETF::Filters ETF::Rendering etfcore
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
    VTK::FiltersCore VTK::ImagingCore VTK::ImagingGeneral VTK::ImagingMath VTK::ImagingStatistics
    VTK::IOImage VTK::IOLegacy
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
    VTK::InteractionStyle VTK::RenderingFreeType VTK::TestingRendering)
  vtk_module_autoinit(TARGETS ${test_name} MODULES
    VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
  target_include_directories(${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME Cxx.${test_name} COMMAND ${test_name}
    -D "${ETF_DATA_DIR}" -V "${ETF_BASELINE_DIR}" -T "${ETF_TEST_OUTPUT_DIR}")
  set_tests_properties(Cxx.${test_name} PROPERTIES LABELS "vtk"
    FAIL_REGULAR_EXPRESSION "ERROR:;Segmentation fault")
endforeach ()
