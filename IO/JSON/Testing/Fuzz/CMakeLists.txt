# libFuzzer harness of vtkETFJSONReader (issue 8). Built only with
# VTKETF_BUILD_FUZZERS=ON and clang; Scripts/run-fuzzer.sh configures a
# separate build (build-fuzz/) with ASan and UBSan on every source and runs it.
add_executable(FuzzETFJSONReader FuzzETFJSONReader.cxx)
target_link_libraries(FuzzETFJSONReader PRIVATE
  vtketf::ETFIOJSON vtketf::ETFCommonTransferFunction VTK::CommonCore)
# -fsanitize=fuzzer brings libFuzzer's main; the rest of the project is
# instrumented by the flags the script passes (-fsanitize=fuzzer-no-link ...).
target_compile_options(FuzzETFJSONReader PRIVATE -fsanitize=fuzzer)
target_link_options(FuzzETFJSONReader PRIVATE -fsanitize=fuzzer)
