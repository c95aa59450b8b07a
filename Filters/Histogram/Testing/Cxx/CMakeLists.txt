vtketf_add_cxx_tests(LINK vtketf::ETFFiltersHistogram vtketf::ETFCommonTransferFunction vtketf::Core)
