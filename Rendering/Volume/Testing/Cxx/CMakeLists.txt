vtketf_add_cxx_tests(LINK vtketf::ETFRenderingVolume vtketf::ETFFiltersMixture vtketf::ETFFiltersHistogram vtketf::ETFCommonTransferFunction vtketf::ETFIOJSON vtketf::Core LABELS rendering)
