vtketf_add_cxx_tests(LINK vtketf::ETFCommonTransferFunction vtketf::Core)
