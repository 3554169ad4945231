# The command-line tool as a user runs it.
function(ompl_infeas_add_cli_test name)
  cmake_parse_arguments(arg "" "ARGS;EXIT;OUTPUT" "" ${ARGN})
  add_test(NAME "cli: ${name}"
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:ompl_infeas_cli> "-DARGS=${arg_ARGS}"
            -DEXPECT_EXIT=${arg_EXIT} "-DEXPECT_OUTPUT=${arg_OUTPUT}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_and_match.cmake")
  set_tests_properties("cli: ${name}" PROPERTIES LABELS cli)
endfunction()

ompl_infeas_add_cli_test(version ARGS --version EXIT 0
  OUTPUT "ompl_infeas ${PROJECT_VERSION}\nOMPL 1\\.([6-9]|[1-9][0-9])\\.[0-9]+ .*CUDA backend: ")
ompl_infeas_add_cli_test(help ARGS --help EXIT 0 OUTPUT "usage: ompl_infeas")
ompl_infeas_add_cli_test(unknown-command ARGS frobnicate EXIT 2
  OUTPUT "unknown command 'frobnicate'.*usage: ompl_infeas")
