vtketf_add_cxx_tests(LINK vtketf::ETFInteractionExplorer vtketf::ETFInteractionEditor
  vtketf::ETFIOVolume vtketf::ETFIOJSON vtketf::ETFFiltersMixture vtketf::ETFRenderingVolume
  vtketf::ETFCommonTransferFunction VTK::RenderingContext2D VTK::RenderingUI
  LABELS rendering explorer)
