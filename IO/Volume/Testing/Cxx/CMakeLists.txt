vtketf_add_cxx_tests(LINK vtketf::ETFIOVolume VTK::IOXML VTK::IOLegacy LABELS io)
