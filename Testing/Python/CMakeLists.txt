# Python tests, run with the interpreter that has VTK (/usr/bin/python3 on Debian)
# and the build tree's vtketf package first on PYTHONPATH.
if (NOT ETF_WRAP_PYTHON)
  return ()
endif ()
file(GLOB etf_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
foreach (test_source IN LISTS etf_python_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_test(NAME Python.${test_name}
    COMMAND "${Python3_EXECUTABLE}" "${test_source}"
      -D "${ETF_DATA_DIR}" -V "${ETF_BASELINE_DIR}" -T "${ETF_TEST_OUTPUT_DIR}")
  set_tests_properties(Python.${test_name} PROPERTIES LABELS "python"
    ENVIRONMENT "PYTHONPATH=${ETF_PYTHONPATH}")
endforeach ()
