find_package(GTest REQUIRED)
include(GoogleTest)

# Every test has a time limit, so that a hang fails its test instead of
# stalling the whole run. Under the sanitizers code runs several times slower.
set(MBA_TEST_TIMEOUT 300 CACHE STRING "Seconds a test may run before CTest stops it")
if(MBA_SANITIZE)
  math(EXPR MBA_TEST_TIMEOUT "${MBA_TEST_TIMEOUT} * 4")
endif()

# mba_default_timeouts(): gives the tests added so far in this folder that
# have no TIMEOUT of their own the default one. Called at the end of every
# CMakeLists.txt that adds tests with add_test.
function(mba_default_timeouts)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_test IN LISTS _tests)
    get_test_property(${_test} TIMEOUT _timeout)
    if(NOT _timeout)
      set_tests_properties(${_test} PROPERTIES TIMEOUT ${MBA_TEST_TIMEOUT})
    endif()
  endforeach()
endfunction()

# mba_add_test(<folder> <modules...>): one test executable per folder of tests.
function(mba_add_test folder)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  set(_target test_${folder})
  list(TRANSFORM ARGN PREPEND mba::)
  add_executable(${_target} ${_sources})
  target_link_libraries(${_target} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${_target} PRIVATE MBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # What several folders' tests share (support/: starting processes).
  target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder} TIMEOUT ${MBA_TEST_TIMEOUT})
endfunction()

mba_add_test(geometry geometry)
mba_add_test(core core)
mba_add_test(trace trace)
mba_add_test(io io)
mba_add_test(nav nav)
mba_add_test(pddl pddl)
mba_add_test(planner planner paper_problems)
mba_add_test(reactive reactive paper_problems application)
mba_add_test(sim sim)
# The localizer on the simulator's readings: the nav and sim modules together.
mba_add_test(localization nav sim)
mba_add_test(behaviors behaviors)
mba_add_test(application application paper_problems)
mba_add_test(motivations motivations application)
mba_add_test(scenario scenario)
# The end-to-end runs call `mba plan` as an external planner.
target_compile_definitions(test_scenario PRIVATE MBA_CLI="$<TARGET_FILE:mba>")
add_dependencies(test_scenario mba)
mba_add_test(viz viz scenario)
# MBA's modules as processes on the network: the simulator, the decision
# layer (and the planner) started, watched and killed by the tests.
mba_add_test(network scenario net)
target_compile_definitions(test_network PRIVATE MBA_CLI="$<TARGET_FILE:mba>")
add_dependencies(test_network mba)
# Under the sanitizers the decision layer is several times slower: the
# simulator it drives runs slower too, so that it keeps up.
if(MBA_SANITIZE)
  target_compile_definitions(test_network PRIVATE MBA_SIM_RATE=4.0)
endif()
# Threaded code; .ci/run runs this label under ThreadSanitizer too.
mba_add_test(threaded core planner reactive paper_problems)
# The net module on Cyclone DDS: wire types, QoS, loopback publish/subscribe
# (each test on a DDS domain of its own, 120-160: tests/net/test_domains.hpp),
# and `mba echo` as a user runs it.
mba_add_test(net net)
target_compile_definitions(test_net PRIVATE MBA_CLI="$<TARGET_FILE:mba>")
add_dependencies(test_net mba)
# The corpus of hostile inputs: every reader refuses each with its error.
mba_add_test(hostile scenario application nav pddl)
# The evaluation module, the lab map and the stand-still watch.
mba_add_test(evaluation evaluation)
# The decision-quality suite on its fixed 20 scenarios: minutes of runs, in a
# test of its own labelled `decision` too, so that sanitizer runs can leave
# it out (-LE decision).
add_executable(test_decision ${CMAKE_CURRENT_SOURCE_DIR}/evaluation/decision/decision_quality_test.cpp)
target_link_libraries(test_decision PRIVATE mba::evaluation GTest::gtest GTest::gtest_main)
target_compile_definitions(test_decision PRIVATE MBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_decision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
add_test(NAME DecisionQuality.FixedTwentyScenarios COMMAND test_decision
         --gtest_filter=DecisionQuality.FixedTwentyScenarios)
set_tests_properties(DecisionQuality.FixedTwentyScenarios PROPERTIES LABELS "evaluation;decision" TIMEOUT 1500)
add_test(NAME DecisionQuality.TheHardestScenarios COMMAND test_decision --gtest_filter=DecisionQuality.TheHardestScenarios)
set_tests_properties(DecisionQuality.TheHardestScenarios PROPERTIES LABELS "evaluation;decision" TIMEOUT 1500)

# Whole-project checks.
add_test(NAME check.format COMMAND ${PROJECT_SOURCE_DIR}/tools/check-format.sh)
add_test(NAME check.architecture COMMAND ${PROJECT_SOURCE_DIR}/tools/check-architecture.sh)
add_test(NAME check.self_contained COMMAND ${PROJECT_SOURCE_DIR}/tools/check-self-contained.sh)
# Every test CTest knows has a TIMEOUT and a name without raw bytes in it
# (this one reads them all from CTest).
add_test(NAME check.tests COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -P
                                  ${PROJECT_SOURCE_DIR}/tools/check-tests.cmake)
set_tests_properties(check.format check.architecture check.self_contained check.tests PROPERTIES LABELS checks)

# The command-line tool, as a user runs it.
add_subdirectory(cli)

mba_default_timeouts()
