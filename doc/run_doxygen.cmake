# Runs Doxygen on the configured Doxyfile and fails if it printed any warning.
#   cmake -DDOXYGEN=... -DDOC_DIR=... -P run_doxygen.cmake
file(REMOVE "${DOC_DIR}/warnings.log")
execute_process(COMMAND "${DOXYGEN}" Doxyfile WORKING_DIRECTORY "${DOC_DIR}" RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "doxygen failed (exit code ${code})")
endif()
file(READ "${DOC_DIR}/warnings.log" warnings)
if(NOT warnings STREQUAL "")
  message(FATAL_ERROR "the manual has Doxygen warnings:\n${warnings}")
endif()
message(STATUS "manual: ${DOC_DIR}/html/index.html")
