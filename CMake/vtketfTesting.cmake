# Test registration shared by every module's Testing/ folder.
#
# C++ and Python tests run as  Test -D <Data> -V <baseline dir> -T <temporary dir>
# (the vtkTesting conventions). A test fails on a non-zero exit, and also when
# it prints what VTK 9.1 prints for vtkErrorMacro / vtkWarningMacro through
# vtkLogger ("ERR|", "WARN|") or the classic output window ("ERROR:",
# "Warning:"): tests that provoke errors on purpose catch them with an observer
# (Testing/Support/etfTestUtilities.h). Exit code 125 (VTK_SKIP_RETURN_CODE)
# means a capability is missing: the test is reported as skipped.

set(VTKETF_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
set(VTKETF_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/Testing/Data")
set(VTKETF_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(VTKETF_TEST_SUPPORT_DIR "${PROJECT_SOURCE_DIR}/Testing/Support")
# What a Python test finds on sys.path: the build tree's vtketf package, then
# Testing/Support (etf_test_support.py: check(), exit_code(), data_dir() ...).
# ":" separates PYTHONPATH entries here (";" separates ENVIRONMENT entries).
set(VTKETF_TEST_PYTHONPATH "${VTKETF_PYTHONPATH}:${VTKETF_TEST_SUPPORT_DIR}")
set(VTKETF_TEST_FAIL_REGEX "ERR\\|;WARN\\|;ERROR:;Warning:;Segmentation fault")
file(MAKE_DIRECTORY "${VTKETF_TEST_OUTPUT_DIR}")
# VTK modules every C++ test may use (readers, imaging, rendering, testing).
set(VTKETF_TEST_VTK_LIBRARIES
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::ImagingCore VTK::ImagingGeneral VTK::ImagingMath VTK::ImagingStatistics
  VTK::IOImage VTK::IOLegacy
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle VTK::RenderingFreeType VTK::TestingRendering
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingUI)
set(VTKETF_TEST_AUTOINIT_MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
  VTK::RenderingContextOpenGL2)

# The module a Testing/<kind> folder belongs to, as "CommonTransferFunction".
function (_vtketf_test_module_name var)
  get_filename_component(testing_dir "${CMAKE_CURRENT_SOURCE_DIR}" DIRECTORY)
  get_filename_component(module_dir "${testing_dir}" DIRECTORY)
  file(RELATIVE_PATH relative "${PROJECT_SOURCE_DIR}" "${module_dir}")
  string(REPLACE "/" "" name "${relative}")
  set("${var}" "${name}" PARENT_SCOPE)
endfunction ()

# vtketf_add_cxx_tests(LINK <targets...> [LABELS <labels...>])
# Every Test*.cxx of the current folder becomes one program and one test
# <Module>.Cxx.<Test>; baselines are read from ../Data/Baseline.
function (vtketf_add_cxx_tests)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "" "LINK;LABELS")
  _vtketf_test_module_name(module)
  get_filename_component(testing_dir "${CMAKE_CURRENT_SOURCE_DIR}" DIRECTORY)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
  foreach (source IN LISTS sources)
    get_filename_component(name "${source}" NAME_WE)
    add_executable(${name} "${source}")
    target_link_libraries(${name} PRIVATE ${arg_LINK} ${VTKETF_TEST_VTK_LIBRARIES})
    target_include_directories(${name} PRIVATE
      "${CMAKE_CURRENT_SOURCE_DIR}" "${VTKETF_TEST_SUPPORT_DIR}")
    vtk_module_autoinit(TARGETS ${name} MODULES ${VTKETF_TEST_AUTOINIT_MODULES})
    add_test(NAME ${module}.Cxx.${name} COMMAND ${name}
      -D "${VTKETF_DATA_DIR}" -V "${testing_dir}/Data/Baseline" -T "${VTKETF_TEST_OUTPUT_DIR}")
    set_tests_properties(${module}.Cxx.${name} PROPERTIES
      LABELS "${module};${arg_LABELS}"
      FAIL_REGULAR_EXPRESSION "${VTKETF_TEST_FAIL_REGEX}"
      SKIP_RETURN_CODE 125)
  endforeach ()
endfunction ()

# vtketf_add_python_tests([LABELS <labels...>]): every Test*.py of the current
# folder, run with the interpreter VTK belongs to and VTKETF_TEST_PYTHONPATH
# (the build tree's vtketf package first, then the shared etf_test_support).
function (vtketf_add_python_tests)
  if (NOT VTKETF_WRAP_PYTHON)
    return ()
  endif ()
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "" "LABELS")
  _vtketf_test_module_name(module)
  get_filename_component(testing_dir "${CMAKE_CURRENT_SOURCE_DIR}" DIRECTORY)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
  foreach (source IN LISTS sources)
    get_filename_component(name "${source}" NAME_WE)
    add_test(NAME ${module}.Python.${name}
      COMMAND "${Python3_EXECUTABLE}" "${source}"
        -D "${VTKETF_DATA_DIR}" -V "${testing_dir}/Data/Baseline" -T "${VTKETF_TEST_OUTPUT_DIR}")
    set_tests_properties(${module}.Python.${name} PROPERTIES
      LABELS "${module};python;${arg_LABELS}"
      FAIL_REGULAR_EXPRESSION "${VTKETF_TEST_FAIL_REGEX}"
      SKIP_RETURN_CODE 125
      ENVIRONMENT "PYTHONPATH=${VTKETF_TEST_PYTHONPATH};VTKETF_TEST_DATA=${VTKETF_TEST_DATA_DIR};VTKETF_TEST_SUPPORT=${VTKETF_TEST_SUPPORT_DIR}")
  endforeach ()
endfunction ()
