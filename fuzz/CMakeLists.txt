# libFuzzer targets for the project's parsers (clang only): make fuzz builds
# and runs them for a while each, from the seed corpora in fuzz/corpus/.
function(mba_add_fuzzer name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE MBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

mba_add_fuzzer(image mba::nav)
mba_add_fuzzer(map_file mba::nav)
mba_add_fuzzer(scenario_file mba::scenario)
mba_add_fuzzer(event_log mba::viz)
mba_add_fuzzer(pddl mba::pddl)
mba_add_fuzzer(application_file mba::application)
mba_add_fuzzer(expression mba::application)
