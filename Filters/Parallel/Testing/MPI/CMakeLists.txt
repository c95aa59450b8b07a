# TestPETFFeatureHistogramMPI: the reductions over 2 and 3 MPI ranks
# (mpiexec, vtkMPIController from VTK::ParallelMPI). Where this VTK has no
# ParallelMPI or no mpiexec is found, the tests are registered as skipped
# (exit 125) so that the gap shows in the ctest summary.
find_program(VTKETF_MPIEXEC NAMES mpiexec mpirun)
set(vtketf_mpi_tests FiltersParallel.MPI.TestPETFFeatureHistogramMPI2 FiltersParallel.MPI.TestPETFFeatureHistogramMPI3)
if (TARGET VTK::ParallelMPI AND VTKETF_MPIEXEC)
  add_executable(TestPETFFeatureHistogramMPI TestPETFFeatureHistogramMPI.cxx)
  target_link_libraries(TestPETFFeatureHistogramMPI PRIVATE
    vtketf::ETFFiltersParallel vtketf::ETFFiltersMixture vtketf::ETFFiltersHistogram
    vtketf::ETFCommonTransferFunction VTK::ParallelCore VTK::ParallelMPI ${VTKETF_TEST_VTK_LIBRARIES})
  target_include_directories(TestPETFFeatureHistogramMPI PRIVATE "${VTKETF_TEST_SUPPORT_DIR}")
  foreach (ranks IN ITEMS 2 3)
    # --oversubscribe: 3 ranks on a 2-core machine; root allowed in CI containers.
    add_test(NAME FiltersParallel.MPI.TestPETFFeatureHistogramMPI${ranks}
      COMMAND "${VTKETF_MPIEXEC}" -n ${ranks} --oversubscribe $<TARGET_FILE:TestPETFFeatureHistogramMPI>)
    set_tests_properties(FiltersParallel.MPI.TestPETFFeatureHistogramMPI${ranks} PROPERTIES
      PROCESSORS ${ranks} TIMEOUT 150
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach ()
else ()
  foreach (test IN LISTS vtketf_mpi_tests)
    add_test(NAME ${test} COMMAND sh -c "echo 'VTK::ParallelMPI or mpiexec not available: skipped'; exit 125")
  endforeach ()
endif ()
set_tests_properties(${vtketf_mpi_tests} PROPERTIES
  LABELS "FiltersParallel;mpi"
  FAIL_REGULAR_EXPRESSION "${VTKETF_TEST_FAIL_REGEX}"
  SKIP_RETURN_CODE 125)
