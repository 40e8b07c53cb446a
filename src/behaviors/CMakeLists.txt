mba_add_module(NAME behaviors DEPENDS core nav geometry LIBS fmt::fmt nlohmann_json::nlohmann_json)
