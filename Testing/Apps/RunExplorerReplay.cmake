# Runs etf-explore --replay on the tooth with the recorded Fig. 7 session
# (Documentation/images/tooth-fig7.log, written by Examples/Python/tooth_fig7.py)
# and checks what the replay must have done to the set: the noisy ETF (centre
# value 123.9) deleted, the low-value ETF moved to (109.88, 24.95), the dentin
# ETF subdivided (6 ETFs again), and the explorer window written.
# Arguments: PROGRAM, INPUT, LOG, PREFIX.
file(REMOVE "${PREFIX}-explorer.png" "${PREFIX}-explorer-etf.json")
execute_process(COMMAND "${PROGRAM}" "${INPUT}" --output "${PREFIX}" --plot-size 128
    --sample-distance 1 --no-window --replay "${LOG}"
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if (NOT result EQUAL 0)
  message(FATAL_ERROR "etf-explore exited with ${result}")
endif ()
if (NOT output MATCHES "replayed [^\n]*: [0-9]+ frames \\([1-9][0-9]* while dragging\\), [0-9]+ thumbnails")
  message(FATAL_ERROR "etf-explore did not report a replay with drag frames")
endif ()
foreach (suffix IN ITEMS explorer.png explorer-etf.json)
  if (NOT EXISTS "${PREFIX}-${suffix}")
    message(FATAL_ERROR "etf-explore did not write ${PREFIX}-${suffix}")
  endif ()
endforeach ()
file(READ "${PREFIX}-explorer-etf.json" json)
string(REGEX MATCHALL "\"center\"" centers "${json}")
list(LENGTH centers count)
if (NOT count EQUAL 6)
  message(FATAL_ERROR "after the replay the set has ${count} ETFs, not 6 (6 - 1 deleted + 1 subdivided)")
endif ()
if (NOT json MATCHES "109\\.87[0-9]*,[ \n]*24\\.94")
  message(FATAL_ERROR "the moved ETF is not at (109.87, 24.94)")
endif ()
if (json MATCHES "123\\.9[0-9]*,[ \n]*42\\.7")
  message(FATAL_ERROR "the noisy ETF (123.9, 42.7) was not deleted")
endif ()
