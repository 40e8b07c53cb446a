# The net module: MBA on Cyclone DDS, in ROS 2's wire types (docs/ROS2.md).
find_package(CycloneDDS REQUIRED)

# The message types come from the IDL files in idl/, through idlc, at build
# time: CycloneDDS's own idlc_generate writes a C struct and a topic
# descriptor (the serialiser's program) for each type. BASE_DIR keeps the
# folders, so that the generated headers are included as "net/idl/<pkg>.h".
# Final extensibility is what ROS 2 puts on the wire (plain XCDR1); it is
# idlc's default too, stated here because interoperation depends on it.
enable_language(C)
file(GLOB _mba_net_idl CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/*.idl)
idlc_generate(TARGET mba_net_idl FILES ${_mba_net_idl} BASE_DIR ${PROJECT_SOURCE_DIR}/src DEFAULT_EXTENSIBILITY final)

# idlc's output is C (compound literals, designated initialisers): it is
# compiled as C, in a library of its own, without the project's C++ warning
# flags, which do not apply to code that is not ours.
add_library(mba_net_types STATIC)
set_target_properties(mba_net_types PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(mba_net_types PRIVATE mba_net_idl)
target_include_directories(mba_net_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(mba_net_types PUBLIC CycloneDDS::ddsc)

mba_add_module(NAME net DEPENDS core geometry planner pddl LIBS mba_net_types CycloneDDS::ddsc fmt::fmt)
