# Compiler flags shared by every target of the project, gathered on one
# interface library so that each module links it instead of repeating them.
add_library(mba_compile_options INTERFACE)
target_compile_options(mba_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Woverloaded-virtual -Wcast-align -Wimplicit-fallthrough
  # GCC 12 warns on C++20 designated initializers that leave members at their defaults.
  -Wno-missing-field-initializers
  $<$<BOOL:${MBA_WERROR}>:-Werror>)

if(MBA_SANITIZE)
  string(REPLACE "," ";" _mba_sanitizers "${MBA_SANITIZE}")
  foreach(_san IN LISTS _mba_sanitizers)
    if(NOT _san MATCHES "^(address|undefined|thread|fuzzer-no-link)$")
      message(FATAL_ERROR
              "MBA_SANITIZE: unknown sanitizer '${_san}' (expected address, undefined, thread or fuzzer-no-link)")
    endif()
  endforeach()
  # GCC's "undefined" leaves out a double converted to an integer it does not
  # fit (clang's includes it): every number read from a file passes there.
  set(_mba_sanitize "${MBA_SANITIZE}")
  if("undefined" IN_LIST _mba_sanitizers)
    string(APPEND _mba_sanitize ",float-cast-overflow")
  endif()
  target_compile_options(mba_compile_options INTERFACE
    -fsanitize=${_mba_sanitize} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(mba_compile_options INTERFACE -fsanitize=${_mba_sanitize})
endif()
