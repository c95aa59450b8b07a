vtketf_add_cxx_tests(LINK vtketf::ETFIOJSON vtketf::ETFCommonTransferFunction vtketf::Core)
