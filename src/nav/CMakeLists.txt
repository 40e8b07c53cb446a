find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
mba_add_module(NAME nav DEPENDS geometry io LIBS fmt::fmt yaml-cpp PNG::PNG)
