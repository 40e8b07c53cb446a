# mba_add_module(NAME <module> [DEPENDS <modules...>] [LIBS <targets...>])
#
# Declares the library of one architecture module: every .cpp in its folder,
# its public headers beside them (included as "<module>/<file>.hpp").
# DEPENDS names other MBA modules; tests/architecture checks that a module's
# includes stay within what it declares here.
function(mba_add_module)
  cmake_parse_arguments(ARG "" "NAME" "DEPENDS;LIBS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  set(_target mba_${ARG_NAME})
  if(_sources)
    add_library(${_target} STATIC ${_sources})
    set(_scope PUBLIC)
  else()
    add_library(${_target} INTERFACE)
    set(_scope INTERFACE)
  endif()
  add_library(mba::${ARG_NAME} ALIAS ${_target})
  target_include_directories(${_target} ${_scope} ${PROJECT_SOURCE_DIR}/src)
  list(TRANSFORM ARG_DEPENDS PREPEND mba::)
  target_link_libraries(${_target} ${_scope} ${ARG_DEPENDS} ${ARG_LIBS} mba_compile_options)
endfunction()
