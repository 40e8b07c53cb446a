set(_mba $<TARGET_FILE:mba>)
set(_out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME cli.help COMMAND ${_mba} --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "Subcommands:.*demo")
add_test(NAME cli.version COMMAND ${_mba} --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^mba [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli.demo_help COMMAND ${_mba} demo --help)
set_tests_properties(cli.demo_help PROPERTIES PASS_REGULAR_EXPRESSION "--duration")
add_test(NAME cli.unknown_subcommand COMMAND ${_mba} dance)
set_tests_properties(cli.unknown_subcommand PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.no_subcommand COMMAND ${_mba})
set_tests_properties(cli.no_subcommand PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.demo_bad_duration COMMAND ${_mba} demo --duration -5)
set_tests_properties(cli.demo_bad_duration PROPERTIES WILL_FAIL TRUE)

# The demo prints the trace and is byte-for-byte the same on a second run.
add_test(NAME cli.demo_is_deterministic
         COMMAND ${CMAKE_COMMAND} -DMBA=${_mba} -DOUT=${_out}/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
set_tests_properties(cli.demo_is_deterministic PROPERTIES LABELS cli)
set_tests_properties(cli.help cli.version cli.demo_help cli.unknown_subcommand cli.no_subcommand cli.demo_bad_duration
                     PROPERTIES LABELS cli)
