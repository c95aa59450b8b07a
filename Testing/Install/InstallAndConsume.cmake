# Installs the build tree into a fresh prefix, then
#  1. configures, builds and runs Consumer/ (a tiny external project) that
#     finds the prefix with find_package(vtketf) alone;
#  2. imports vtketf in Python from the prefix alone (the build tree is not on
#     PYTHONPATH), so the install rules and the installed RPATHs are exercised.
# Arguments: BUILD_DIR, PREFIX, CONSUMER_SOURCE, CONSUMER_BINARY, PYTHON,
# PYTHON_WRAPPED, PYTHON_DESTINATION.
file(REMOVE_RECURSE "${PREFIX}" "${CONSUMER_BINARY}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE result OUTPUT_QUIET)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif ()

execute_process(COMMAND "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE}" -B "${CONSUMER_BINARY}"
    "-DCMAKE_PREFIX_PATH=${PREFIX}" -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "find_package(vtketf) from ${PREFIX} failed:\n${output}${errors}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${CONSUMER_BINARY}"
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${output}${errors}")
endif ()
execute_process(COMMAND "${CONSUMER_BINARY}/vtketf-consumer"
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if (NOT result EQUAL 0)
  message(FATAL_ERROR "the consumer failed: ${result}")
endif ()

if (NOT PYTHON_WRAPPED)
  return ()
endif ()
set(ENV{PYTHONPATH} "${PREFIX}/${PYTHON_DESTINATION}")
execute_process(COMMAND "${PYTHON}" -c [[
import vtketf, sys
from vtketf import vtkGMMHistogramFilter, vtkEllipsoidalGaussianTransferFunction, vtkETFFeatureHistogram
from vtketf import vtkEllipsoidalGaussianVolumeMapper
prefix = sys.argv[1]
assert vtketf.__file__.startswith(prefix), vtketf.__file__
f = vtkEllipsoidalGaussianTransferFunction()
assert f.AddFunctionFromRadii((1.0, 2.0), 3.0, 1.0, 30.0, 0.5, (1.0, 0.0, 0.0)) == 0
assert f.GetNumberOfFunctions() == 1
assert vtkETFFeatureHistogram().GetUsedRange(0) == (0.0, 1.0)
print("imported from", vtketf.__file__)
]] "${PREFIX}" RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "importing the installed vtketf failed: ${result}")
endif ()
