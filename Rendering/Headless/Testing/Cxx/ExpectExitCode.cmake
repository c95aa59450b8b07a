# cmake -DPROGRAM=<program> -DEXPECTED=<exit code> -P ExpectExitCode.cmake
# Runs the program and fails unless it exits with EXPECTED.
execute_process(COMMAND "${PROGRAM}" RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${PROGRAM} exited with ${result}:\n${out}")
if (NOT result EQUAL EXPECTED)
  message(FATAL_ERROR "expected exit code ${EXPECTED}, got ${result}\n${err}")
endif ()
