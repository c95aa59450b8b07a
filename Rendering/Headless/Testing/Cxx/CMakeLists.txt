vtketf_add_cxx_tests(LINK vtketf::ETFRenderingHeadless vtketf::ETFRenderingVolume vtketf::ETFCommonTransferFunction LABELS rendering)
