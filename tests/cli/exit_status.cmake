# Runs COMMAND with ARGS (a ;-list) and fails unless it exits with EXPECT;
# prints what it printed, for PASS_REGULAR_EXPRESSION to read.
execute_process(COMMAND ${COMMAND} ${ARGS} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT status EQUAL EXPECT)
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT}")
endif()
