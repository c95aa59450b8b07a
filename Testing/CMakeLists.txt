set(ETF_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
set(ETF_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(ETF_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${ETF_TEST_OUTPUT_DIR}")

add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
