find_package(benchmark REQUIRED)

# One executable per benchmark file: bench_<name> from <name>_bench.cpp.
function(mba_add_benchmark name)
  add_executable(bench_${name} ${name}_bench.cpp)
  target_link_libraries(bench_${name} PRIVATE ${ARGN} benchmark::benchmark benchmark::benchmark_main mba_compile_options)
endfunction()

mba_add_benchmark(decision_cycle mba::core)
