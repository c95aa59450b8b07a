vtketf_add_cxx_tests(LINK vtketf::ETFFiltersMixture vtketf::ETFFiltersHistogram vtketf::ETFCommonTransferFunction vtketf::Core)
