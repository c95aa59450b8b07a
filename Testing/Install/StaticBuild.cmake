# Configures the whole project with BUILD_SHARED_LIBS=OFF (no Python wrapping,
# no apps), builds the Core tests and runs them.
# Arguments: SOURCE_DIR, BINARY_DIR, PYTHON.
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${BINARY_DIR}"
    -DBUILD_SHARED_LIBS=OFF -DVTKETF_WRAP_PYTHON=OFF -DVTKETF_BUILD_APPS=OFF
    -DCMAKE_BUILD_TYPE=Release "-DPython3_EXECUTABLE=${PYTHON}"
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "static configure failed:\n${output}${errors}")
endif ()
# Every Core test the configured tree knows (Core.<program>), and three modules.
execute_process(COMMAND "${CMAKE_CTEST_COMMAND}" -N -L "^core$" WORKING_DIRECTORY "${BINARY_DIR}"
  OUTPUT_VARIABLE listing)
string(REGEX MATCHALL "Core\\.[A-Za-z0-9_]+" core_tests "${listing}")
string(REPLACE "Core." "" targets "${core_tests}")
if (NOT targets)
  message(FATAL_ERROR "the static build lists no Core tests")
endif ()
list(APPEND targets ETFCommonTransferFunction ETFFiltersHistogram ETFFiltersMixture)
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target ${targets}
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "static build failed:\n${output}${errors}")
endif ()
execute_process(COMMAND "${CMAKE_CTEST_COMMAND}" -L "^core$" --output-on-failure
  WORKING_DIRECTORY "${BINARY_DIR}" RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if (NOT result EQUAL 0)
  message(FATAL_ERROR "the Core tests failed in the static build")
endif ()
if (NOT EXISTS "${BINARY_DIR}/lib/libvtketfCore.a")
  message(FATAL_ERROR "no static libvtketfCore.a was built")
endif ()
