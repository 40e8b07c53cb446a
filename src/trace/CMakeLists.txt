mba_add_module(NAME trace DEPENDS core geometry LIBS fmt::fmt nlohmann_json::nlohmann_json)
