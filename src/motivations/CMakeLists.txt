mba_add_module(NAME motivations DEPENDS core nav geometry LIBS fmt::fmt nlohmann_json::nlohmann_json)
