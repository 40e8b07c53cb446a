# bench_ipc's report from a results file alone: a recorded peer counts though
# it is not installed here, and no planner runs, since every outcome is there.
# A fresh copy for every run, in a folder of the test's own: a run that did
# plan would append to it.
add_test(NAME bench.ipc_report_from_record
         COMMAND ${CMAKE_COMMAND} "-DFIRST=${CMAKE_COMMAND}|-E|copy|${CMAKE_CURRENT_SOURCE_DIR}/record.jsonl|@OUT@/record.jsonl"
                 "-DTHEN=$<TARGET_FILE:bench_ipc>|${CMAKE_CURRENT_SOURCE_DIR}/ipc|--time-limit|60|--instances|all|--results|@OUT@/record.jsonl"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/in_temp_dir.cmake)
set_tests_properties(
  bench.ipc_report_from_record
  PROPERTIES ENVIRONMENT "MBA_OPTIC=;MBA_POPF=;MBA_VAL="
             PASS_REGULAR_EXPRESSION
             "tiny-temporal +2 \\|      1     0.010    1.00 \\|      2     1.000    2.00.*on the 1 instances mba and optic both solve, median first plan: mba 0.010 s, optic 0.500 s\noptic solves 1 that mba does not: tiny-temporal 2"
             FAIL_REGULAR_EXPRESSION "popf +first|\\[[0-9]+/[0-9]+\\][^\n]*[^)\n]\n"
             LABELS bench)

# Defined with the tests (tests/CMakeLists.txt); absent when they are not built.
if(COMMAND mba_default_timeouts)
  mba_default_timeouts()
endif()
