# Installs the build tree into a fresh prefix and imports vtketf from there
# alone (the build tree is not on PYTHONPATH), so the install rules and the
# installed RPATHs are exercised. Arguments: BUILD_DIR, PREFIX, PYTHON.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE result OUTPUT_QUIET)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif ()
set(ENV{PYTHONPATH} "${PREFIX}/lib/python3/dist-packages")
execute_process(COMMAND "${PYTHON}" -c [[
import vtketf, sys
from vtketf import vtkGMMHistogramFilter, vtkEllipsoidalGaussianTransferFunction
from vtketf import vtkEllipsoidalGaussianVolumeMapper
prefix = sys.argv[1]
assert vtketf.__file__.startswith(prefix), vtketf.__file__
f = vtkEllipsoidalGaussianTransferFunction()
assert f.AddFunctionFromRadii((1.0, 2.0), 3.0, 1.0, 30.0, 0.5, (1.0, 0.0, 0.0)) == 0
assert f.GetNumberOfFunctions() == 1
print("imported from", vtketf.__file__)
]] "${PREFIX}" RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "importing the installed vtketf failed: ${result}")
endif ()
