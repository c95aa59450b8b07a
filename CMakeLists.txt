cmake_minimum_required(VERSION 3.16)
# C is enabled too: VTK's MPI dependencies look for MPI_C (see platform notes).
project(vtketf VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")

include(GNUInstallDirs)
# Programs in bin/, libraries in lib/, as in an install tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed libraries find each other, and programs find them, relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN" "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(VTKETF_BUILD_TESTING "Build the tests" ON)
option(VTKETF_BUILD_APPS "Build etf-explore and the benchmarks" ON)
# libFuzzer targets (IO/JSON/Testing/Fuzz); clang only: Scripts/run-fuzzer.sh.
option(VTKETF_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The ParaView plugin (Plugin/, Documentation/paraview.md): the same modules
# built a second time, against ParaView's VTK 9.2, in a build directory of
# their own (Scripts/install-paraview.sh prepares ParaView_DIR). ParaView's
# plugin macros scan and build the modules, so the standalone module build,
# its Python wrapping, the apps and the module tests below are skipped.
option(VTKETF_BUILD_PARAVIEW_PLUGIN
  "Build the ParaView plugin against ParaView's VTK (instead of the system-VTK build)" OFF)
if (VTKETF_BUILD_PARAVIEW_PLUGIN)
  if (VTKETF_BUILD_TESTING)
    include(CTest) # here: ctest reads the tests from the top build folder
  endif ()
  add_subdirectory(Core)
  add_subdirectory(Plugin)
  return ()
endif ()
# An explicit component list: without one, Debian's VTK fails on Qt5 files.
# Every module linked anywhere in the project must be listed here.
set(vtketf_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc IOCore
  ParallelCore RenderingCore RenderingOpenGL2 RenderingUI RenderingVolume RenderingVolumeOpenGL2
  jsoncpp
  CommonTransforms RenderingContext2D
  # IO/Volume (every volume format) and Interaction/Explorer (Context2D items)
  IOImage IOLegacy IOXML InteractionStyle RenderingContextOpenGL2 ViewsContext2D)
# What the modules themselves need (vtketf-config.cmake asks for these).
set(vtketf_vtk_module_components ${vtketf_vtk_components})
if (VTKETF_BUILD_APPS OR VTKETF_BUILD_TESTING)
  list(APPEND vtketf_vtk_components
    FiltersCore ImagingCore ImagingGeneral ImagingMath ImagingStatistics
    IOImage IOLegacy InteractionStyle RenderingFreeType TestingRendering
    RenderingContextOpenGL2 ViewsContext2D ViewsCore)
endif ()
# ParallelMPI only for the multi-process test of Filters/Parallel (skipped without it).
find_package(VTK 9.1 REQUIRED COMPONENTS ${vtketf_vtk_components}
  OPTIONAL_COMPONENTS Python WrappingPythonCore ParallelMPI)

# Python wrapping only where this VTK has it (VTK::WrappingPythonCore).
set(vtketf_python_default OFF)
if (TARGET VTK::WrappingPythonCore)
  set(vtketf_python_default ON)
endif ()
option(VTKETF_WRAP_PYTHON "Wrap the VTK classes for Python" ${vtketf_python_default})
if (VTKETF_WRAP_PYTHON AND NOT TARGET VTK::WrappingPythonCore)
  message(FATAL_ERROR "VTKETF_WRAP_PYTHON is ON but this VTK (${VTK_DIR}) has no Python "
    "wrapping (VTK::WrappingPythonCore): turn it OFF or use a VTK built with Python.")
endif ()

# The headless EGL window is needed only where VTK cannot render without X by
# itself (before 9.4, VTK picks EGL at run time) and only where EGL exists.
find_package(OpenGL COMPONENTS EGL)
set(vtketf_headless_default OFF)
if (TARGET OpenGL::EGL AND VTK_VERSION VERSION_LESS 9.4)
  set(vtketf_headless_default ON)
endif ()
option(VTKETF_BUILD_HEADLESS "Build vtkEGLHeadlessRenderWindow (VTK < 9.4 with EGL)"
  ${vtketf_headless_default})
if (VTKETF_BUILD_HEADLESS AND NOT (TARGET OpenGL::EGL AND VTK_VERSION VERSION_LESS 9.4))
  message(FATAL_ERROR "VTKETF_BUILD_HEADLESS needs libEGL (OpenGL::EGL) and a VTK older than "
    "9.4 (this is ${VTK_VERSION}; 9.4 renders headless through EGL by itself): turn it OFF.")
endif ()

# Plain C++ maths, no VTK: EM, greedy EM, ETF algebra, the segment integral.
add_subdirectory(Core)

# The VTK modules, in pipeline order (one vtk.module per module folder, as in
# VTK itself: vtk_module_build add_subdirectory()s each).
set(vtketf_module_dirs
  Common/TransferFunction
  IO/JSON
  Filters/Histogram
  Filters/Mixture
  Filters/Parallel
  Rendering/Volume
  Rendering/Reference
  Interaction/Editor
  IO/Volume
  Interaction/Explorer)
if (VTKETF_BUILD_HEADLESS)
  list(APPEND vtketf_module_dirs Rendering/Headless)
endif ()
set(vtketf_module_files)
foreach (dir IN LISTS vtketf_module_dirs)
  list(APPEND vtketf_module_files "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/vtk.module")
endforeach ()
vtk_module_scan(
  MODULE_FILES        ${vtketf_module_files}
  WANT_BY_DEFAULT     ON
  PROVIDES_MODULES    vtketf_modules
  ENABLE_TESTS        OFF)
vtk_module_build(
  MODULES             ${vtketf_modules}
  PACKAGE             vtketf
  INSTALL_EXPORT      vtketf
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtketf"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtketf"
  VERSION             "${PROJECT_VERSION}")

if (VTKETF_WRAP_PYTHON)
  find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
  # Where this VTK keeps its own Python modules, relative to the prefix.
  if (DEFINED VTK_PYTHONPATH)
    set(vtketf_python_destination "${VTK_PYTHONPATH}")
  else ()
    vtk_module_python_default_destination(vtketf_python_destination)
  endif ()
  vtk_module_wrap_python(
    MODULES             ${vtketf_modules}
    TARGET              vtketf::ETFPython
    INSTALL_EXPORT      vtketfPython
    PYTHON_PACKAGE      "vtketf"
    MODULE_DESTINATION  "${vtketf_python_destination}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtketf"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF)
  set(vtketf_python_files __init__.py arrays.py)
  foreach (file IN LISTS vtketf_python_files)
    configure_file("Wrapping/Python/vtketf/${file}"
      "${CMAKE_BINARY_DIR}/${vtketf_python_destination}/vtketf/${file}" COPYONLY)
    install(FILES "Wrapping/Python/vtketf/${file}"
      DESTINATION "${vtketf_python_destination}/vtketf")
  endforeach ()
  set(VTKETF_PYTHONPATH "${CMAKE_BINARY_DIR}/${vtketf_python_destination}")
endif ()

# find_package(vtketf) from an install tree (CMake/vtketf-config.cmake.in).
include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/vtketf-config.cmake.in
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/vtketf/vtketf-config.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtketf")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/vtketf/vtketf-config-version.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/vtketf/vtketf-config.cmake"
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/vtketf/vtketf-config-version.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtketf")

if (VTKETF_BUILD_APPS)
  add_subdirectory(Apps)
  add_subdirectory(Benchmarks)
endif ()

if (VTKETF_BUILD_TESTING)
  include(CTest)
  enable_testing()
  include(vtketfTesting)
  add_subdirectory(Core/Testing)
  foreach (dir IN LISTS vtketf_module_dirs)
    foreach (kind IN ITEMS Cxx Python)
      if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/Testing/${kind}/CMakeLists.txt")
        add_subdirectory("${dir}/Testing/${kind}")
      endif ()
    endforeach ()
  endforeach ()
  add_subdirectory(Testing)
endif ()

if (VTKETF_BUILD_FUZZERS)
  if (CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(IO/JSON/Testing/Fuzz)
  else ()
    message(WARNING "VTKETF_BUILD_FUZZERS needs clang (libFuzzer); "
      "${CMAKE_CXX_COMPILER_ID} builds no fuzzer (Scripts/run-fuzzer.sh configures one)")
  endif ()
endif ()
