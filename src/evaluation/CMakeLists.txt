mba_add_module(NAME evaluation DEPENDS scenario motivations application nav io geometry LIBS fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
