find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
mba_add_module(NAME viz DEPENDS nav geometry io LIBS fmt::fmt nlohmann_json::nlohmann_json PkgConfig::CAIRO)
