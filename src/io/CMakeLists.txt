find_package(yaml-cpp REQUIRED)
mba_add_module(NAME io LIBS fmt::fmt yaml-cpp)
