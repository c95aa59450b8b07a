# Runs etf-explore as the README's main job does (smaller images, no window)
# and checks its outputs: exit code, the printed components, the three files
# and the JSON document format.
# Arguments: PROGRAM, INPUT, PREFIX.
file(REMOVE "${PREFIX}-histogram.png" "${PREFIX}-etf.json" "${PREFIX}-render.png")
execute_process(COMMAND "${PROGRAM}" "${INPUT}" --output "${PREFIX}" --plot-size 128
    --sample-distance 1 --no-window
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if (NOT result EQUAL 0)
  message(FATAL_ERROR "etf-explore exited with ${result}")
endif ()
if (NOT output MATCHES "[0-9]+ components \\(value, gradient magnitude")
  message(FATAL_ERROR "etf-explore printed no component table")
endif ()
foreach (suffix IN ITEMS histogram.png etf.json render.png)
  if (NOT EXISTS "${PREFIX}-${suffix}")
    message(FATAL_ERROR "etf-explore did not write ${PREFIX}-${suffix}")
  endif ()
endforeach ()
file(READ "${PREFIX}-etf.json" json)
if (NOT json MATCHES "\"format\" *: *\"vtketf-transfer-function\"")
  message(FATAL_ERROR "${PREFIX}-etf.json is not an ETF document")
endif ()
