mba_add_module(NAME planner DEPENDS pddl LIBS fmt::fmt)

# The robot domain, compiled in from its .pddl file (which stays the one to edit).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/domains/mba/domain.pddl)
file(READ ${PROJECT_SOURCE_DIR}/domains/mba/domain.pddl MBA_ROBOT_DOMAIN)
configure_file(robot_domain_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/robot_domain_text.cpp @ONLY)
target_sources(mba_planner PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/robot_domain_text.cpp)
