vtketf_add_cxx_tests(LINK vtketf::ETFFiltersParallel vtketf::ETFFiltersMixture vtketf::ETFFiltersHistogram vtketf::ETFCommonTransferFunction VTK::ParallelCore)
