cmake_minimum_required(VERSION 3.16)
# C is enabled too: VTK's MPI dependencies look for MPI_C (see platform notes).
project(EllipsoidalGaussianTF VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Programs in bin/, libraries in lib/, as in an install tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(ETF_BUILD_TESTING "Build the tests" ON)
option(ETF_WRAP_PYTHON "Wrap the VTK classes for Python" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# An explicit component list: without one, Debian's VTK fails on Qt5 files.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc
  FiltersCore ImagingCore ImagingGeneral ImagingMath ImagingStatistics
  IOCore IOImage IOLegacy
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  InteractionStyle RenderingFreeType TestingRendering
  jsoncpp
  OPTIONAL_COMPONENTS Python WrappingPythonCore)

# Plain C++ maths, no VTK: EM, greedy EM, ETF algebra, the segment integral.
add_subdirectory(Core)

# The VTK modules (one vtk.module per module directory, as in VTK itself).
set(etf_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module")
vtk_module_scan(
  MODULE_FILES        ${etf_module_files}
  REQUEST_MODULES     ETF::Filters ETF::Rendering
  PROVIDES_MODULES    etf_modules
  ENABLE_TESTS        OFF)
vtk_module_build(
  MODULES             ${etf_modules}
  INSTALL_EXPORT      ETF
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtketf"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtketf"
  VERSION             "${PROJECT_VERSION}")

if (ETF_WRAP_PYTHON)
  find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
  # Relative to the build or install prefix, as Debian's VTK lays it out.
  set(etf_python_destination "lib/python3/dist-packages")
  vtk_module_wrap_python(
    MODULES             ${etf_modules}
    TARGET              ETF::Python
    INSTALL_EXPORT      ETFPython
    PYTHON_PACKAGE      "vtketf"
    MODULE_DESTINATION  "${etf_python_destination}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtketf"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF)
  configure_file(Wrapping/Python/vtketf/__init__.py
    "${CMAKE_BINARY_DIR}/${etf_python_destination}/vtketf/__init__.py" COPYONLY)
  install(FILES Wrapping/Python/vtketf/__init__.py
    DESTINATION "${etf_python_destination}/vtketf")
  set(ETF_PYTHONPATH "${CMAKE_BINARY_DIR}/${etf_python_destination}")
endif ()

add_subdirectory(Apps)
add_subdirectory(Benchmarks)

if (ETF_BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()
