# Problems of the paper's domain written directly, for the planner's tests
# and benchmarks: random instances, their optimum by dynamic programming,
# and the problem for given goals. The application layer makes the same
# problems from applications/paper.yaml at run time; these are fixtures.
add_library(mba_paper_problems STATIC robot_problem.cpp robot_instances.cpp robot_optimum.cpp)
target_include_directories(mba_paper_problems PUBLIC ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(mba_paper_problems PUBLIC mba::reactive mba::pddl fmt::fmt PRIVATE mba_compile_options)
add_library(mba::paper_problems ALIAS mba_paper_problems)
