# Runs one command and checks its exit status and output; a ctest test driver.
#   cmake -DCOMMAND=exe -DARGS="a|b" -DEXPECT_EXIT=0 -DEXPECT_OUTPUT=regex [-DREJECT_OUTPUT=regex] -P run_and_match.cmake
# ARGS are separated by '|'. Output is stdout and stderr together.
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND "${COMMAND}" ${args} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 120)
set(all "${out}${err}")
if(NOT "${status}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "${COMMAND} ${ARGS}: exit status '${status}', expected ${EXPECT_EXIT}\n${all}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT all MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "${COMMAND} ${ARGS}: output does not match '${EXPECT_OUTPUT}':\n${all}")
endif()
if(DEFINED REJECT_OUTPUT AND all MATCHES "${REJECT_OUTPUT}")
  message(FATAL_ERROR "${COMMAND} ${ARGS}: output matches '${REJECT_OUTPUT}':\n${all}")
endif()
message(STATUS "${all}")
