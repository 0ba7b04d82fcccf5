# Runs a program and checks both its exit status and its output, for the
# tools' smoke tests (CTest's PASS_REGULAR_EXPRESSION alone ignores the exit
# status).  Arguments, as -D definitions before -P:
#   COMMAND  the program and its arguments, ';'-separated
#   STATUS   "zero" or "nonzero"
#   REGEX    a regular expression the combined stdout and stderr must match
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(text "${out}${err}")
if(STATUS STREQUAL "zero" AND NOT status EQUAL 0)
  message(FATAL_ERROR "exit status ${status}, expected 0:\n${text}")
endif()
if(STATUS STREQUAL "nonzero" AND status EQUAL 0)
  message(FATAL_ERROR "exit status 0, expected a failure:\n${text}")
endif()
if(NOT text MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match '${REGEX}':\n${text}")
endif()
