mba_add_module(NAME core DEPENDS geometry io LIBS fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
