# check-settings-docs.cmake: docs/SCENARIOS.md's tables of settings are what
# the parts declare: the text between its settings markers must be what
# `mba settings scenarios/aaai/trial1.yaml --markdown` prints.
#   cmake -DMBA=build/bin/mba -DSOURCE_DIR=. -P tools/check-settings-docs.cmake
# With -DWRITE=1 it writes the tables into the document instead.
if(NOT MBA OR NOT SOURCE_DIR)
  message(FATAL_ERROR "check-settings-docs: expected -DMBA=<mba binary> -DSOURCE_DIR=<project>")
endif()
set(_doc ${SOURCE_DIR}/docs/SCENARIOS.md)
set(_begin "<!-- settings: begin (mba settings scenarios/aaai/trial1.yaml --markdown) -->\n")
set(_end "<!-- settings: end -->")
execute_process(COMMAND ${MBA} settings ${SOURCE_DIR}/scenarios/aaai/trial1.yaml --markdown
                OUTPUT_VARIABLE _tables RESULT_VARIABLE _status ERROR_VARIABLE _error)
if(NOT _status EQUAL 0)
  message(FATAL_ERROR "check-settings-docs: mba settings failed: ${_error}")
endif()
file(READ ${_doc} _text)
string(FIND "${_text}" "${_begin}" _at_begin)
string(FIND "${_text}" "${_end}" _at_end)
if(_at_begin EQUAL -1 OR _at_end EQUAL -1)
  message(FATAL_ERROR "check-settings-docs: ${_doc} has no settings markers")
endif()
string(LENGTH "${_begin}" _begin_length)
math(EXPR _from "${_at_begin} + ${_begin_length}")
math(EXPR _length "${_at_end} - ${_from}")
string(SUBSTRING "${_text}" ${_from} ${_length} _documented)
if(WRITE)
  string(SUBSTRING "${_text}" 0 ${_from} _head)
  string(SUBSTRING "${_text}" ${_at_end} -1 _tail)
  file(WRITE ${_doc} "${_head}${_tables}${_tail}")
  message(STATUS "check-settings-docs: wrote the tables into ${_doc}")
elseif(NOT _documented STREQUAL _tables)
  message(FATAL_ERROR "check-settings-docs: ${_doc}'s tables of settings differ from what the parts declare; "
                      "run: cmake -DMBA=${MBA} -DSOURCE_DIR=${SOURCE_DIR} -DWRITE=1 -P ${CMAKE_CURRENT_LIST_FILE}")
else()
  message(STATUS "check-settings-docs: the tables are what the parts declare")
endif()
