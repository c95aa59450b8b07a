vtketf_add_cxx_tests(LINK vtketf::ETFFiltersMixture vtketf::ETFCommonTransferFunction vtketf::Core)
