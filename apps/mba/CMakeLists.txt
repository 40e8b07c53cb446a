file(GLOB _mba_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mba ${_mba_app_sources})
target_link_libraries(mba PRIVATE mba::core mba::trace mba::nav mba::scenario mba::sim_node mba::evaluation mba::viz mba::planner mba::net CLI11::CLI11 fmt::fmt)
target_compile_definitions(mba PRIVATE MBA_VERSION="${PROJECT_VERSION}")
