# Runs `grainpulse ui --script SCRIPT` and passes when it FAILS with a
# non-zero exit and a message matching EXPECT (e.g. "unknown_label.gpscript:3: ").
execute_process(COMMAND ${GRAINPULSE} ui --script ${SCRIPT} --out ${OUT} --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "expected a failure, got exit 0\n${out}${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "exit ${rc}, but stderr does not match '${EXPECT}':\n${err}")
endif()
message(STATUS "exit ${rc}: ${err}")
