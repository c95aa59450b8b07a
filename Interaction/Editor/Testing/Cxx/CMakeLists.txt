vtketf_add_cxx_tests(LINK vtketf::ETFInteractionEditor vtketf::ETFFiltersMixture
  vtketf::ETFCommonTransferFunction vtketf::ETFIOJSON
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::ViewsContext2D VTK::ViewsCore
  LABELS editor)
