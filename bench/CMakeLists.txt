find_package(benchmark REQUIRED)

# One executable per benchmark file: bench_<name> from <name>_bench.cpp.
function(mba_add_benchmark name)
  add_executable(bench_${name} ${name}_bench.cpp)
  target_link_libraries(bench_${name} PRIVATE ${ARGN} benchmark::benchmark benchmark::benchmark_main mba_compile_options)
  target_compile_definitions(bench_${name} PRIVATE MBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

mba_add_benchmark(decision_cycle mba::core mba::scenario)
mba_add_benchmark(navigation mba::nav mba::sim)
mba_add_benchmark(simulator mba::sim)
mba_add_benchmark(scenario mba::scenario)
mba_add_benchmark(replanning mba::reactive mba::paper_problems)

# Planning quality needs seconds per instance and a table, not Google
# Benchmark's repetitions: a command of its own (see docs/PERFORMANCE.md).
add_executable(bench_planner planner_quality.cpp)
target_link_libraries(bench_planner PRIVATE mba::planner mba::paper_problems CLI11::CLI11 fmt::fmt mba_compile_options)
target_compile_definitions(bench_planner PRIVATE MBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The modules as processes on the network: a command too, as it starts
# `mba run` and `mba planner serve` and runs for about a minute.
add_executable(bench_network network_bench.cpp)
target_link_libraries(bench_network PRIVATE mba::scenario mba::sim_node CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                                            mba_compile_options)
target_include_directories(bench_network PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bench_network PRIVATE MBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MBA_CLI="$<TARGET_FILE:mba>")
add_dependencies(bench_network mba)

# The IPC temporal sets, beside OPTIC and POPF: a command, as each instance
# takes up to a minute per planner.
add_executable(bench_ipc ipc_bench.cpp)
target_link_libraries(bench_ipc PRIVATE mba::planner mba::pddl CLI11::CLI11 fmt::fmt mba_compile_options)
target_compile_definitions(bench_ipc PRIVATE MBA_CLI="$<TARGET_FILE:mba>")
add_dependencies(bench_ipc mba)

if(MBA_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/bench ${CMAKE_CURRENT_BINARY_DIR}/tests)
endif()
