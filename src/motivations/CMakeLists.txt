mba_add_module(NAME motivations DEPENDS core nav geometry reactive planner pddl application io LIBS fmt::fmt nlohmann_json::nlohmann_json)
