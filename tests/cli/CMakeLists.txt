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

# mba map ...
set(_waypoints ${PROJECT_SOURCE_DIR}/maps/office.waypoints.yaml)
add_test(NAME cli.map_help COMMAND ${_mba} map --help)
set_tests_properties(cli.map_help PROPERTIES PASS_REGULAR_EXPRESSION "check.*path.*distances.*draw")
add_test(NAME cli.map_check_waypoints COMMAND ${_mba} map check ${_waypoints})
set_tests_properties(cli.map_check_waypoints PROPERTIES PASS_REGULAR_EXPRESSION
                     "800 x 400 cells of 0.05 m.*waypoint p8.*ok: every waypoint reachable")
add_test(NAME cli.map_check_map COMMAND ${_mba} map check ${PROJECT_SOURCE_DIR}/maps/office.yaml)
set_tests_properties(cli.map_check_map PROPERTIES PASS_REGULAR_EXPRESSION "mode trinary.*ok")
add_test(NAME cli.map_path COMMAND ${_mba} map path ${_waypoints} --from p1 --to p6)
set_tests_properties(cli.map_path PROPERTIES PASS_REGULAR_EXPRESSION "p1 -> p6: 3[5-9]\\.[0-9][0-9] m")
add_test(NAME cli.map_path_unknown_waypoint COMMAND ${_mba} map path ${_waypoints} --from p1 --to p42)
set_tests_properties(cli.map_path_unknown_waypoint PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.map_distances COMMAND ${_mba} map distances ${_waypoints})
set_tests_properties(cli.map_distances PROPERTIES PASS_REGULAR_EXPRESSION "p1 +0\\.00 +[0-9]+\\.[0-9][0-9]")
add_test(NAME cli.map_distances_json COMMAND ${_mba} map distances ${_waypoints} --json)
set_tests_properties(cli.map_distances_json PROPERTIES PASS_REGULAR_EXPRESSION "\"waypoints\": \\[")
add_test(NAME cli.map_check_bad_file COMMAND ${_mba} map check ${CMAKE_CURRENT_SOURCE_DIR}/bad_map.yaml)
set_tests_properties(cli.map_check_bad_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.map_check_bad_file_message COMMAND ${_mba} map check ${CMAKE_CURRENT_SOURCE_DIR}/bad_map.yaml)
set_tests_properties(cli.map_check_bad_file_message PROPERTIES PASS_REGULAR_EXPRESSION
                     "bad_map.yaml:2:13: resolution: expected a positive number of metres per cell, got 'fine'")
add_test(NAME cli.map_draw COMMAND ${_mba} map draw ${PROJECT_SOURCE_DIR}/maps/office.draw.yaml
                                    --out ${_out}/drawn/office.yaml)
set_tests_properties(cli.map_draw PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*office.yaml")
set_tests_properties(cli.map_help cli.map_check_waypoints cli.map_check_map cli.map_path cli.map_path_unknown_waypoint
                     cli.map_distances cli.map_distances_json cli.map_check_bad_file cli.map_check_bad_file_message
                     cli.map_draw PROPERTIES LABELS cli)
