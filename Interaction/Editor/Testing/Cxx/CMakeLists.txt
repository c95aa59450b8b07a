vtketf_add_cxx_tests(LINK vtketf::ETFInteractionEditor vtketf::ETFFiltersMixture
  vtketf::ETFCommonTransferFunction vtketf::ETFIOJSON
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::ViewsContext2D VTK::ViewsCore
  LABELS editor)
# The plain geometry helpers are private to the module (not exported):
# their unit test compiles them in.
target_sources(TestEditorGeometry PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../vtkETFEditorGeometry.cxx")
target_include_directories(TestEditorGeometry PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
