# Tests that belong to no single module: the test machinery itself, the
# install tree, the main job. Each module's own tests are in <Module>/Testing.

# The failure regex must catch what VTK prints for vtkErrorMacro: this test
# emits one on purpose and exits 0, so it passes only if the regex fails it.
add_executable(TestErrorMacroFailsTest Support/TestErrorMacroFailsTest.cxx)
target_link_libraries(TestErrorMacroFailsTest PRIVATE VTK::CommonCore)
add_test(NAME Testing.ErrorMacroFailsTest COMMAND TestErrorMacroFailsTest)
set_tests_properties(Testing.ErrorMacroFailsTest PROPERTIES LABELS "Testing"
  FAIL_REGULAR_EXPRESSION "${VTKETF_TEST_FAIL_REGEX}" WILL_FAIL TRUE)

# A static build: configures the whole project with BUILD_SHARED_LIBS=OFF (this
# failed at generate time while Core was in no export set), builds the Core
# tests and runs them.
add_test(NAME Testing.StaticBuild
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBINARY_DIR=${CMAKE_BINARY_DIR}/Testing/static-build
    -DPYTHON=${Python3_EXECUTABLE}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/StaticBuild.cmake")
set_tests_properties(Testing.StaticBuild PROPERTIES LABELS "Testing;install" TIMEOUT 900)

# Installs the build tree into a fresh prefix; a tiny external project finds it
# with find_package(vtketf) and links the modules; Python imports vtketf from
# the prefix alone.
add_test(NAME Testing.InstallTree
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DPREFIX=${CMAKE_BINARY_DIR}/Testing/install-prefix
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/Install/Consumer
    -DCONSUMER_BINARY=${CMAKE_BINARY_DIR}/Testing/install-consumer
    -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_WRAPPED=${VTKETF_WRAP_PYTHON}
    -DPYTHON_DESTINATION=${vtketf_python_destination}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/InstallAndConsume.cmake")
set_tests_properties(Testing.InstallTree PROPERTIES LABELS "Testing;install" TIMEOUT 900)

# The README's first Python example, run as written, against a baseline.
if (VTKETF_WRAP_PYTHON)
  add_test(NAME Testing.Python.TestReadmeExample
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestReadmeExample.py")
  set_tests_properties(Testing.Python.TestReadmeExample PROPERTIES LABELS "Testing;python;rendering"
    FAIL_REGULAR_EXPRESSION "${VTKETF_TEST_FAIL_REGEX}"
    ENVIRONMENT "PYTHONPATH=${VTKETF_TEST_PYTHONPATH}")
  # The explorer example (Examples/Python/explorer.py), run as written, off screen.
  add_test(NAME Testing.Python.TestExplorerExample
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestExplorerExample.py")
  set_tests_properties(Testing.Python.TestExplorerExample PROPERTIES
    LABELS "Testing;python;rendering;explorer"
    FAIL_REGULAR_EXPRESSION "${VTKETF_TEST_FAIL_REGEX}"
    ENVIRONMENT "PYTHONPATH=${VTKETF_TEST_PYTHONPATH}")
endif ()

# The README's main job, end to end (renders: needs a display or EGL).
if (NOT TARGET etf-explore)
  return ()
endif ()
add_test(NAME Apps.MainJob
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:etf-explore>
    -DINPUT=${VTKETF_DATA_DIR}/engine_ct.nhdr -DPREFIX=${VTKETF_TEST_OUTPUT_DIR}/mainjob-engine
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Apps/RunMainJob.cmake")
set_tests_properties(Apps.MainJob PROPERTIES LABELS "Apps")

# The explorer replaying the recorded Fig. 7 session on the tooth, headless.
add_test(NAME Apps.ExplorerReplay
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:etf-explore>
    -DINPUT=${VTKETF_DATA_DIR}/tooth_ct.nhdr
    -DLOG=${PROJECT_SOURCE_DIR}/Documentation/images/tooth-fig7.log
    -DPREFIX=${VTKETF_TEST_OUTPUT_DIR}/explorer-replay-tooth
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Apps/RunExplorerReplay.cmake")
set_tests_properties(Apps.ExplorerReplay PROPERTIES LABELS "Apps;explorer" TIMEOUT 900)
