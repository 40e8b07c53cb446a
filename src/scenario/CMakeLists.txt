mba_add_module(NAME scenario DEPENDS core trace behaviors motivations nav sim io geometry viz net bridge LIBS fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
