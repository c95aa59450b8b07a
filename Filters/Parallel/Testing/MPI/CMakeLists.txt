# TestPETFFeatureHistogramMPI: the reductions over 2 and 3 MPI ranks
# (mpiexec, vtkMPIController from VTK::ParallelMPI). Where this VTK has no
# ParallelMPI or FindMPI finds no mpiexec, the tests are registered as skipped
# (exit 125) so that the gap shows in the ctest summary.
# The launcher is FindMPI's: MPIEXEC_EXECUTABLE MPIEXEC_NUMPROC_FLAG n
# MPIEXEC_PREFLAGS VTKETF_MPIEXEC_EXTRA_FLAGS program MPIEXEC_POSTFLAGS.
find_package(MPI QUIET COMPONENTS C)
# 3 ranks on a 2-core machine: Open MPI refuses more ranks than cores unless
# told to oversubscribe (MPICH and others oversubscribe without a flag, and
# would reject Open MPI's). Open MPI's mpiexec names itself in --version
# ("mpiexec (OpenRTE) 4.1.4", "mpiexec (Open MPI) 5.0.3"); FindMPI's
# MPI_C_LIBRARY_VERSION_STRING is only set with MPI_DETERMINE_LIBRARY_VERSION.
set(vtketf_mpiexec_extra_default "")
if (MPIEXEC_EXECUTABLE)
  execute_process(COMMAND "${MPIEXEC_EXECUTABLE}" --version
    OUTPUT_VARIABLE vtketf_mpiexec_version ERROR_VARIABLE vtketf_mpiexec_version
    RESULT_VARIABLE vtketf_mpiexec_result TIMEOUT 20)
  if (vtketf_mpiexec_version MATCHES "OpenRTE|Open MPI")
    set(vtketf_mpiexec_extra_default "--oversubscribe")
  endif ()
endif ()
set(VTKETF_MPIEXEC_EXTRA_FLAGS "${vtketf_mpiexec_extra_default}" CACHE STRING
  "Flags after MPIEXEC_PREFLAGS for the MPI tests (default: --oversubscribe with Open MPI, none otherwise)")
set(vtketf_mpi_tests FiltersParallel.MPI.TestPETFFeatureHistogramMPI2 FiltersParallel.MPI.TestPETFFeatureHistogramMPI3)
if (TARGET VTK::ParallelMPI AND MPIEXEC_EXECUTABLE)
  add_executable(TestPETFFeatureHistogramMPI TestPETFFeatureHistogramMPI.cxx)
  target_link_libraries(TestPETFFeatureHistogramMPI PRIVATE
    vtketf::ETFFiltersParallel vtketf::ETFFiltersMixture vtketf::ETFFiltersHistogram
    vtketf::ETFCommonTransferFunction VTK::ParallelCore VTK::ParallelMPI ${VTKETF_TEST_VTK_LIBRARIES})
  target_include_directories(TestPETFFeatureHistogramMPI PRIVATE "${VTKETF_TEST_SUPPORT_DIR}")
  separate_arguments(vtketf_mpiexec_preflags UNIX_COMMAND "${MPIEXEC_PREFLAGS} ${VTKETF_MPIEXEC_EXTRA_FLAGS}")
  separate_arguments(vtketf_mpiexec_postflags UNIX_COMMAND "${MPIEXEC_POSTFLAGS}")
  foreach (ranks IN ITEMS 2 3)
    add_test(NAME FiltersParallel.MPI.TestPETFFeatureHistogramMPI${ranks}
      COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${vtketf_mpiexec_preflags}
        $<TARGET_FILE:TestPETFFeatureHistogramMPI> ${vtketf_mpiexec_postflags})
    # Open MPI's environment: root allowed (CI containers) and, with the flag
    # above cleared, oversubscription allowed still; other MPIs ignore it.
    set_tests_properties(FiltersParallel.MPI.TestPETFFeatureHistogramMPI${ranks} PROPERTIES
      PROCESSORS ${ranks} TIMEOUT 150
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach ()
else ()
  foreach (test IN LISTS vtketf_mpi_tests)
    add_test(NAME ${test} COMMAND sh -c "echo 'VTK::ParallelMPI or mpiexec (FindMPI) not available: skipped'; exit 125")
  endforeach ()
endif ()
set_tests_properties(${vtketf_mpi_tests} PROPERTIES
  LABELS "FiltersParallel;mpi"
  FAIL_REGULAR_EXPRESSION "${VTKETF_TEST_FAIL_REGEX}"
  SKIP_RETURN_CODE 125)
