# Runs FIRST, then THEN if given (each a command with its arguments
# separated by '|'), with every @OUT@ in them replaced by a temporary
# folder of the test's own, removed afterwards whatever happened: two test
# runs at once never share a folder, and none is left behind. Prints what
# the commands print, and fails when one of them does.
execute_process(COMMAND mktemp -d /tmp/mba-cli-XXXXXX OUTPUT_VARIABLE dir OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE made)
if(NOT made EQUAL 0)
  message(FATAL_ERROR "cannot make a temporary folder")
endif()
set(status 0)
foreach(step FIRST THEN)
  if(NOT DEFINED ${step} OR NOT status EQUAL 0)
    continue()
  endif()
  string(REPLACE "@OUT@" "${dir}" command "${${step}}")
  string(REPLACE "|" ";" command "${command}")
  execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  execute_process(COMMAND ${CMAKE_COMMAND} -E echo "${out}${err}")
endforeach()
file(REMOVE_RECURSE "${dir}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "exited with ${status}")
endif()
