vtketf_add_cxx_tests(LINK vtketf::ETFFiltersParallel vtketf::ETFFiltersMixture vtketf::ETFFiltersHistogram vtketf::ETFCommonTransferFunction VTK::ParallelCore)
# The multi-process test (mpiexec -n 2 and -n 3) has its own folder: it links
# VTK::ParallelMPI and runs under mpiexec, not as the tests above.
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../MPI" "${CMAKE_CURRENT_BINARY_DIR}/../MPI")
