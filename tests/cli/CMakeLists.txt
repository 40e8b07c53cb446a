set(_mba $<TARGET_FILE:mba>)
# A command that writes files runs in a temporary folder of its own (@OUT@):
# add_test(NAME ... COMMAND ${_in_temp} "-DFIRST=${_mba}|run|...|--out|@OUT@/x" -P ${_temp_script})
set(_in_temp ${CMAKE_COMMAND})
set(_temp_script ${PROJECT_SOURCE_DIR}/tests/support/in_temp_dir.cmake)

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
         COMMAND ${_in_temp} "-DFIRST=${CMAKE_COMMAND}|-DMBA=${_mba}|-DOUT=@OUT@|-P|${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake"
                 -P ${_temp_script})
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
add_test(NAME cli.map_draw COMMAND ${_in_temp}
                                    "-DFIRST=${_mba}|map|draw|${PROJECT_SOURCE_DIR}/maps/office.draw.yaml|--out|@OUT@/office.yaml"
                                    -P ${_temp_script})
set_tests_properties(cli.map_draw PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*office.yaml")
set_tests_properties(cli.map_help cli.map_check_waypoints cli.map_check_map cli.map_path cli.map_path_unknown_waypoint
                     cli.map_distances cli.map_distances_json cli.map_check_bad_file cli.map_check_bad_file_message
                     cli.map_draw PROPERTIES LABELS cli)

# mba run, mba tasks
add_test(NAME cli.run_trial1 COMMAND ${_in_temp} "-DFIRST=${_mba}|run|${PROJECT_SOURCE_DIR}/scenarios/aaai/trial1.yaml|--out|@OUT@"
                                      -P ${_temp_script})
set_tests_properties(cli.run_trial1 PROPERTIES PASS_REGULAR_EXPRESSION
                     "04:12  A\\(S\\), E\\(E\\), L\\(E\\), G\\(O/p6\\), D\\(O/p3,p8\\), P\\(ST/p3\\).*2 of 2 tasks completed.*0 collisions.*summary.json")
add_test(NAME cli.run_quiet_seed
         COMMAND ${_in_temp}
                 "-DFIRST=${_mba}|run|${PROJECT_SOURCE_DIR}/scenarios/aaai/trial1.yaml|--quiet|--seed|9|--planner|off|--out|@OUT@"
                 -P ${_temp_script})
set_tests_properties(cli.run_quiet_seed PROPERTIES PASS_REGULAR_EXPRESSION "tasks completed" FAIL_REGULAR_EXPRESSION "00:00  A")
add_test(NAME cli.run_bad_scenario COMMAND ${_mba} run ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenario.yaml)
set_tests_properties(cli.run_bad_scenario PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.run_bad_scenario_message COMMAND ${_mba} run ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenario.yaml)
set_tests_properties(cli.run_bad_scenario_message PROPERTIES PASS_REGULAR_EXPRESSION
                     "bad_scenario.yaml:5:32: guard area: unknown waypoint 'p42'")
add_test(NAME cli.run_bad_planner_flag COMMAND ${_mba} run ${PROJECT_SOURCE_DIR}/scenarios/aaai/trial1.yaml --planner maybe)
set_tests_properties(cli.run_bad_planner_flag PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.app_check COMMAND ${_mba} app check ${PROJECT_SOURCE_DIR}/applications/paper.yaml)
set_tests_properties(cli.app_check PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
                     "parts: the paper's robot.*Deliver-Message \\(D\\): get: go to from, stay.*get-message: at \\?p, the task \\?m does its stage get.*paper.yaml: sound")
# Every part's settings, and docs/SCENARIOS.md's tables of them kept what the parts declare.
add_test(NAME cli.settings COMMAND ${_mba} settings ${PROJECT_SOURCE_DIR}/scenarios/aaai/trial1.yaml)
set_tests_properties(cli.settings PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
                     "motivations: Survive: .*low_battery +number from 0 to 1 +0.25 .*behaviors: Goto: .*max_speed +number from 0.01 to 10 +0.5")
add_test(NAME cli.settings_docs COMMAND ${CMAKE_COMMAND} -DMBA=${_mba} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                                        ${PROJECT_SOURCE_DIR}/tools/check-settings-docs.cmake)
set_tests_properties(cli.settings_docs PROPERTIES LABELS cli)
add_test(NAME cli.settings_no_file COMMAND ${_mba} settings)
set_tests_properties(cli.settings_no_file PROPERTIES LABELS cli WILL_FAIL TRUE)
add_test(NAME cli.app_check_bad_file COMMAND ${_mba} app check ${CMAKE_CURRENT_SOURCE_DIR}/bad_application.yaml)
set_tests_properties(cli.app_check_bad_file PROPERTIES LABELS cli WILL_FAIL TRUE)
add_test(NAME cli.app_check_bad_file_message COMMAND ${_mba} app check ${CMAKE_CURRENT_SOURCE_DIR}/bad_application.yaml)
set_tests_properties(cli.app_check_bad_file_message PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
                     "bad_application.yaml:10:[0-9]+: 'until' is not a waypoint parameter of Wait")
add_test(NAME cli.tasks_app COMMAND ${_mba} tasks --app ${PROJECT_SOURCE_DIR}/applications/paper.yaml)
set_tests_properties(cli.tasks_app PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "G +Guard +area:waypoint\\*")
add_test(NAME cli.tasks COMMAND ${_mba} tasks)
set_tests_properties(cli.tasks PROPERTIES PASS_REGULAR_EXPRESSION "D +Deliver-Message +from:waypoint\\*, to:waypoint\\*")
set_tests_properties(cli.run_trial1 cli.run_quiet_seed cli.run_bad_scenario cli.run_bad_scenario_message
                     cli.run_bad_planner_flag cli.tasks PROPERTIES LABELS cli)
# --realtime paces simulated time to the wall clock: two simulated seconds
# take at least two seconds.
add_test(NAME cli.run_realtime COMMAND ${_in_temp}
                                       "-DFIRST=${_mba}|run|${CMAKE_CURRENT_SOURCE_DIR}/short_run.yaml|--realtime|--quiet|--out|@OUT@"
                                       -P ${_temp_script})
set_tests_properties(cli.run_realtime PROPERTIES PASS_REGULAR_EXPRESSION "00:02 simulated in [2-9]\\.[0-9][0-9] s" LABELS cli)

# mba render
add_test(NAME cli.render COMMAND ${_in_temp}
                                 "-DFIRST=${_mba}|run|${PROJECT_SOURCE_DIR}/scenarios/aaai/trial1.yaml|--quiet|--out|@OUT@"
                                 "-DTHEN=${_mba}|render|@OUT@|--png" -P ${_temp_script})
set_tests_properties(cli.render PROPERTIES PASS_REGULAR_EXPRESSION "map.svg and .*timeline.svg \\(and .png\\)"
                                           LABELS cli)
add_test(NAME cli.render_no_run COMMAND ${_mba} render ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.render_no_run PROPERTIES WILL_FAIL TRUE LABELS cli)

# mba plan and mba validate, on the robot domain's small example.
set(_domain ${PROJECT_SOURCE_DIR}/domains/mba/domain.pddl)
set(_examples ${PROJECT_SOURCE_DIR}/domains/mba/examples)
add_test(NAME cli.plan_small COMMAND ${_mba} plan ${_domain} ${_examples}/small.pddl --anytime --timeout 5)
set_tests_properties(cli.plan_small PROPERTIES PASS_REGULAR_EXPRESSION
                     "100.020000: \\(guard r g1 p1\\) \\[50.000000\\].*; makespan 150.020000, metric 150.080000 \\(solved optimally\\)")
add_test(NAME cli.plan_bad_input COMMAND ${_mba} plan ${_domain} ${_domain})
set_tests_properties(cli.plan_bad_input PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.plan_bad_input_says_where COMMAND ${_mba} plan ${_domain} ${_domain})
set_tests_properties(cli.plan_bad_input_says_where PROPERTIES PASS_REGULAR_EXPRESSION "domain.pddl:14:9: expected \\(problem NAME\\)")
add_test(NAME cli.validate_good COMMAND ${_mba} validate ${_domain} ${_examples}/small.pddl ${_examples}/small.plan)
set_tests_properties(cli.validate_good PROPERTIES PASS_REGULAR_EXPRESSION "^valid: makespan 150.020000, metric 150.080000")
add_test(NAME cli.validate_wrong COMMAND ${_mba} validate ${_domain} ${_examples}/small.pddl ${_examples}/small-wrong.plan)
set_tests_properties(cli.validate_wrong PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.validate_wrong_says_line COMMAND ${_mba} validate ${_domain} ${_examples}/small.pddl ${_examples}/small-wrong.plan)
set_tests_properties(cli.validate_wrong_says_line PROPERTIES PASS_REGULAR_EXPRESSION "invalid: plan line 3: \\(give-message r m1 p3\\) at 30.020000: its condition \\(carrying r m1\\) is false")
# A search schedule of one greedy phase finds the small example's plan; a bad
# schedule is bad input (exit 2) with what was expected.
add_test(NAME cli.plan_search COMMAND ${_mba} plan ${_domain} ${_examples}/small.pddl --search first:5)
set_tests_properties(cli.plan_search PROPERTIES PASS_REGULAR_EXPRESSION "; makespan 150.020000")
add_test(NAME cli.plan_bad_search COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                       -DARGS=plan\;${_domain}\;${_examples}/small.pddl\;--search\;beam:0
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.plan_bad_search PROPERTIES PASS_REGULAR_EXPRESSION "a beam width is a whole number from 1")
# --no-polish belongs to the built-in planner: with another, it is bad input.
add_test(NAME cli.plan_no_polish COMMAND ${_mba} plan ${_domain} ${_examples}/small.pddl --anytime --no-polish --timeout 2)
set_tests_properties(cli.plan_no_polish PROPERTIES PASS_REGULAR_EXPRESSION "; makespan 150.020000")
add_test(NAME cli.plan_no_polish_external COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                       -DARGS=plan\;${_domain}\;${_examples}/small.pddl\;--planner\;popf\;--no-polish
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.plan_no_polish_external PROPERTIES PASS_REGULAR_EXPRESSION "for the built-in planner only")
# A number option is finite and within its bounds: 1e308 seconds would wrap
# when made milliseconds, nan would pass a plain "positive" check.
foreach(_bad 1e308 nan -1)
  add_test(NAME cli.plan_timeout_${_bad} COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                         -DARGS=plan\;${_domain}\;${_examples}/small.pddl\;--timeout\;${_bad}
                                         -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
  set_tests_properties(cli.plan_timeout_${_bad} PROPERTIES PASS_REGULAR_EXPRESSION
                       "--timeout: expected a number from 0.001 to 86400, got '${_bad}'")
endforeach()
# Endless inputs are refused, not read.
add_test(NAME cli.plan_endless_file COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                     -DARGS=plan\;/dev/zero\;${_examples}/small.pddl
                                     -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.plan_endless_file PROPERTIES PASS_REGULAR_EXPRESSION "/dev/zero: not a regular file")
set_tests_properties(cli.plan_small cli.plan_bad_input cli.plan_bad_input_says_where cli.validate_good cli.validate_wrong
                     cli.validate_wrong_says_line cli.plan_search cli.plan_bad_search cli.plan_no_polish
                     cli.plan_no_polish_external cli.plan_timeout_1e308 cli.plan_timeout_nan cli.plan_timeout_-1
                     cli.plan_endless_file PROPERTIES LABELS cli)

# The second floor's map (maps/lab.*) and mba eval.
add_test(NAME cli.map_check_lab COMMAND ${_mba} map check ${PROJECT_SOURCE_DIR}/maps/lab.waypoints.yaml)
set_tests_properties(cli.map_check_lab PROPERTIES PASS_REGULAR_EXPRESSION
                     "720 x 560 cells of 0.05 m.*waypoint p10.*ok: every waypoint reachable")
add_test(NAME cli.eval_help COMMAND ${_mba} eval --help)
set_tests_properties(cli.eval_help PROPERTIES PASS_REGULAR_EXPRESSION
                     "--count.*--seed.*--maps.*--jobs.*--out.*--check.*--scenario.*--seeds")
add_test(NAME cli.eval_bad_count COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2 -DARGS=eval\;--count\;0
                                      -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.eval_bad_count PROPERTIES PASS_REGULAR_EXPRESSION "--count: expected a whole number from 1")
add_test(NAME cli.eval_unknown_map COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2 -DARGS=eval\;--maps\;mars
                                        -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.eval_unknown_map PROPERTIES PASS_REGULAR_EXPRESSION "--maps: no waypoints file")
add_test(NAME cli.eval_unknown_option COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2 -DARGS=eval\;--frobnicate
                                           -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.eval_unknown_option PROPERTIES PASS_REGULAR_EXPRESSION "unexpected argument '--frobnicate'")
# A given scenario file, run on and off: the table, the targets and eval.json.
add_test(NAME cli.eval_scenario
         COMMAND ${_in_temp}
                 "-DFIRST=${_mba}|eval|--scenario|${CMAKE_CURRENT_SOURCE_DIR}/short_run.yaml|--seeds|2|--jobs|2|--out|@OUT@"
                 -P ${_temp_script})
set_tests_properties(cli.eval_scenario PROPERTIES PASS_REGULAR_EXPRESSION
                     "short-run-s1 .*short-run-s2 .*totals over 2 scenarios.*targets.*wrote .*eval.json")
set_tests_properties(cli.map_check_lab cli.eval_help cli.eval_bad_count cli.eval_unknown_map cli.eval_unknown_option
                     cli.eval_scenario PROPERTIES LABELS cli)

# mba request: its help, bad arguments (exit 2, saying which), and no MBA to
# answer (exit 1), on DDS domain 189 of the request tests (tests/scenario/request_bridge_test.cpp).
add_test(NAME cli.request_help COMMAND ${_mba} request --help)
set_tests_properties(cli.request_help PROPERTIES PASS_REGULAR_EXPRESSION
                     "--domain.*--loopback.*--timeout.*guard.*deliver.*cancel.*planner.*accepted: task 12 \\(guard1\\)")
add_test(NAME cli.request_guard_help COMMAND ${_mba} request guard --help)
set_tests_properties(cli.request_guard_help PROPERTIES PASS_REGULAR_EXPRESSION "--area.*--start.*--duration.*--priority.*--id")
add_test(NAME cli.request_no_kind COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2 -DARGS=request
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_no_kind PROPERTIES PASS_REGULAR_EXPRESSION "A subcommand is required")
add_test(NAME cli.request_unknown_kind COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2 -DARGS=request\;patrol
                                            -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_unknown_kind PROPERTIES PASS_REGULAR_EXPRESSION
                     "unknown kind 'patrol' \\(expected guard, deliver, task, cancel or planner\\)")
add_test(NAME cli.request_missing_field COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                             -DARGS=request\;guard\;--area\;p6\;--duration\;360
                                             -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_missing_field PROPERTIES PASS_REGULAR_EXPRESSION "--start is required")
add_test(NAME cli.request_param_twice COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                           -DARGS=request\;task\;--type\;Register\;--param\;desk=desk\;--param\;desk=hall
                                           -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_param_twice PROPERTIES PASS_REGULAR_EXPRESSION "--param: 'desk' is given twice")
add_test(NAME cli.request_bad_time COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                        -DARGS=request\;guard\;--area\;p6\;--start\;4:99\;--duration\;360
                                        -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_bad_time PROPERTIES PASS_REGULAR_EXPRESSION
                     "--start: expected mm:ss or seconds of mission time, got '4:99'")
add_test(NAME cli.request_bad_duration COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                            -DARGS=request\;guard\;--area\;p6\;--start\;4:19\;--duration\;-1
                                            -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_bad_duration PROPERTIES PASS_REGULAR_EXPRESSION
                     "--duration: expected a positive number of seconds, got -1")
add_test(NAME cli.request_bad_switch COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2 -DARGS=request\;planner\;maybe
                                          -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_bad_switch PROPERTIES PASS_REGULAR_EXPRESSION "maybe")
add_test(NAME cli.request_bad_domain COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=2
                                          -DARGS=request\;planner\;on\;--domain\;999
                                          -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_bad_domain PROPERTIES PASS_REGULAR_EXPRESSION "--domain")
add_test(NAME cli.request_no_mba COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_mba} -DEXPECT=1
                                      -DARGS=request\;planner\;on\;--loopback\;--domain\;189\;--timeout\;1
                                      -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.request_no_mba PROPERTIES PASS_REGULAR_EXPRESSION "no MBA answered within 1 s on DDS domain 189")
set_tests_properties(cli.request_help cli.request_guard_help cli.request_no_kind cli.request_unknown_kind
                     cli.request_missing_field cli.request_bad_time cli.request_bad_duration cli.request_bad_switch
                     cli.request_bad_domain cli.request_no_mba cli.request_param_twice PROPERTIES LABELS cli)

# SIGTERM during `mba plan` with an external planner: the planner stopped,
# its working folder removed, exit 1.
add_test(NAME cli.plan_stopped_by_sigterm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stopped_by_signal.sh ${_mba} ${PROJECT_SOURCE_DIR} plan)
set_tests_properties(cli.plan_stopped_by_sigterm PROPERTIES LABELS cli TIMEOUT 60)
add_test(NAME cli.run_stopped_by_sigint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stopped_by_signal.sh ${_mba} ${PROJECT_SOURCE_DIR} run)
set_tests_properties(cli.run_stopped_by_sigint PROPERTIES LABELS cli TIMEOUT 60)

mba_default_timeouts()
