# Tests of the ParaView plugin (labels paraview, mpi): pvbatch serial, pvbatch
# --sym under mpiexec -n 2 and -n 3, a pvpython state round trip. Each runs
# under its own Xvfb started with -displayfd (xvfb-run-displayfd.sh).
get_filename_component(vtketf_pv_prefix "${ParaView_DIR}/../../../.." ABSOLUTE)
find_program(VTKETF_PVBATCH pvbatch HINTS "${vtketf_pv_prefix}/bin" NO_DEFAULT_PATH)
find_program(VTKETF_PVPYTHON pvpython HINTS "${vtketf_pv_prefix}/bin" NO_DEFAULT_PATH)
find_program(VTKETF_MPIEXEC mpiexec)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if (NOT VTKETF_PVBATCH OR NOT VTKETF_PVPYTHON)
  message(FATAL_ERROR "pvbatch / pvpython not found beside ParaView_DIR (${vtketf_pv_prefix}/bin): "
    "prepare the prefix with Scripts/install-paraview.sh")
endif ()

set(plugin_file
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/EllipsoidalGaussianTransferFunctions/EllipsoidalGaussianTransferFunctions.so")
set(temp "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temp}")
set(xvfb "${CMAKE_CURRENT_SOURCE_DIR}/xvfb-run-displayfd.sh")
set(python_dir "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(engine "${temp}/engine_ct_raw.nhdr")
set(common_args --plugin "${plugin_file}" --data "${engine}"
  --baseline "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline" --temp "${temp}")
set(fail_regex "ERROR:;Warning:;ERR\\|;Traceback")
# mpiexec as root in CI containers, more ranks than cores.
set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1)

add_test(NAME ParaView.MakeRawEngine
  COMMAND "${Python3_EXECUTABLE}" "${python_dir}/make_raw_volume.py"
    "${PROJECT_SOURCE_DIR}/Data/engine_ct.nhdr" "${engine}")
set_tests_properties(ParaView.MakeRawEngine PROPERTIES
  LABELS "paraview" FIXTURES_SETUP pv_engine)

add_test(NAME ParaView.SerialBatch
  COMMAND "${xvfb}" "${VTKETF_PVBATCH}" "${python_dir}/TestSerialBatch.py" ${common_args})
set_tests_properties(ParaView.SerialBatch PROPERTIES
  LABELS "paraview" FIXTURES_REQUIRED pv_engine FIXTURES_SETUP pv_serial
  FAIL_REGULAR_EXPRESSION "${fail_regex}")

foreach (ranks IN ITEMS 2 3)
  add_test(NAME ParaView.MPI${ranks}
    COMMAND "${xvfb}" "${VTKETF_MPIEXEC}" -n ${ranks} "${VTKETF_PVBATCH}" --sym
      "${python_dir}/TestMPIBatch.py" ${common_args})
  set_tests_properties(ParaView.MPI${ranks} PROPERTIES
    LABELS "paraview;mpi" FIXTURES_REQUIRED "pv_engine;pv_serial"
    PROCESSORS ${ranks} ENVIRONMENT "${mpi_env}"
    FAIL_REGULAR_EXPRESSION "${fail_regex}")
endforeach ()

add_test(NAME ParaView.StateRoundTrip
  COMMAND "${xvfb}" "${VTKETF_PVPYTHON}" "${python_dir}/TestStateRoundTrip.py" ${common_args})
set_tests_properties(ParaView.StateRoundTrip PROPERTIES
  LABELS "paraview" FIXTURES_REQUIRED pv_engine
  FAIL_REGULAR_EXPRESSION "${fail_regex}")

# The GUI plugin (VTKETF_PARAVIEW_GUI): the ETF editor dock panel, driven in
# the paraview GUI under Xvfb with QTest key events from its Python (PyQt5,
# python3-pyqt5; skipped, exit 125, without it).
if (vtketf_paraview_gui)
  find_program(VTKETF_PARAVIEW_EXE paraview HINTS "${vtketf_pv_prefix}/bin" /usr/bin)
  set(gui_plugin_file
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/EllipsoidalGaussianTransferFunctionsGUI/EllipsoidalGaussianTransferFunctionsGUI.so")
  add_test(NAME ParaView.GUIPanel
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run-paraview-gui.sh" "${VTKETF_PARAVIEW_EXE}"
      "${vtketf_pv_prefix}" "${python_dir}/TestGUIPanel.py" "${temp}/gui_panel_result.txt" 540)
  set_tests_properties(ParaView.GUIPanel PROPERTIES
    LABELS "paraview" FIXTURES_REQUIRED pv_engine TIMEOUT 600 SKIP_RETURN_CODE 125
    ENVIRONMENT "ETF_GUI_PLUGIN=${plugin_file};ETF_GUI_PANEL_PLUGIN=${gui_plugin_file};ETF_GUI_DATA=${engine};ETF_GUI_TEMP=${temp};ETF_GUI_SCREENSHOT=${temp}/paraview-gui-panel.png"
    FAIL_REGULAR_EXPRESSION "ERROR:;^FAIL;ERR\\|")
endif ()
