# Unit tests of the plain C++ maths: no VTK is linked here.
# Every Test*.cxx in this folder is one test program; it returns non-zero on failure.
file(GLOB core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach (test_source IN LISTS core_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(${test_name} "${test_source}")
  target_link_libraries(${test_name} PRIVATE vtketf::Core)
  target_include_directories(${test_name} PRIVATE "${VTKETF_TEST_SUPPORT_DIR}")
  add_test(NAME Core.${test_name} COMMAND ${test_name})
  set_tests_properties(Core.${test_name} PROPERTIES LABELS "Core;core")
endforeach ()
# The one-pass histogram kernel is compiled as in the filter (Filters/Histogram/CMakeLists.txt).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(TestGradientMagnitudeField.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
endif ()
