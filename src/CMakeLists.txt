# Bottom-up, in the order of docs/ARCHITECTURE.md.
add_subdirectory(geometry)
add_subdirectory(core)
add_subdirectory(trace)
