set(ETF_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
set(ETF_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(ETF_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${ETF_TEST_OUTPUT_DIR}")

add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)

if (ETF_WRAP_PYTHON)
  add_test(NAME Install.PythonImport
    COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DPREFIX=${CMAKE_BINARY_DIR}/Testing/install-prefix -DPYTHON=${Python3_EXECUTABLE}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/InstallAndImport.cmake")
  set_tests_properties(Install.PythonImport PROPERTIES LABELS "python")
endif ()

# The README's main job, end to end (renders: needs a display or EGL).
add_test(NAME Apps.MainJob
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:etf-explore>
    -DINPUT=${ETF_DATA_DIR}/engine_ct.nhdr -DPREFIX=${ETF_TEST_OUTPUT_DIR}/mainjob-engine
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Apps/RunMainJob.cmake")
set_tests_properties(Apps.MainJob PROPERTIES LABELS "apps")
