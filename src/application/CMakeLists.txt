mba_add_module(NAME application DEPENDS core pddl reactive nav geometry io LIBS fmt::fmt yaml-cpp nlohmann_json::nlohmann_json)

# The paper's application, compiled in from its files (which stay the ones to edit).
set(_app ${PROJECT_SOURCE_DIR}/applications/paper.yaml)
set(_domain ${PROJECT_SOURCE_DIR}/domains/mba/domain.pddl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_app} ${_domain})
file(READ ${_app} MBA_PAPER_APPLICATION)
file(READ ${_domain} MBA_ROBOT_DOMAIN)
configure_file(paper_application_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/paper_application_text.cpp @ONLY)
target_sources(mba_application PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/paper_application_text.cpp)
