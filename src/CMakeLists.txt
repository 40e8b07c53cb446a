# Bottom-up, in the order of docs/ARCHITECTURE.md.
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(nav)
add_subdirectory(sim)
add_subdirectory(core)
add_subdirectory(trace)
