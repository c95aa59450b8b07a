vtketf_add_cxx_tests(LINK vtketf::ETFRenderingHeadless vtketf::ETFRenderingVolume vtketf::ETFCommonTransferFunction vtketf::Core LABELS rendering)

# With no EGL vendor library (libglvnd reads its vendor list from
# __EGL_VENDOR_LIBRARY_FILENAMES) EGL cannot be initialised: the test must
# return VTK's skip code 125, not success and not a failure.
add_test(NAME RenderingHeadless.Cxx.TestEGLHeadlessRenderWindowSkipCode
  COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:TestEGLHeadlessRenderWindow>
    -DEXPECTED=125 -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExitCode.cmake")
set_tests_properties(RenderingHeadless.Cxx.TestEGLHeadlessRenderWindowSkipCode PROPERTIES
  LABELS "RenderingHeadless;rendering"
  ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-vendor.json")
