# The CLI's per-point options, generated from core's parameter registry (cli/point_options.cpp):
# choices by name only, shown by name, and an out-of-range value refused naming the option
# and its range, with exit code 2 (bad input).

# Passes when `bikeofc ARGS...` exits with EXPECTED_EXIT.
function(bikeofc_cli_exit_test name expected_exit)
  add_test(NAME ${name} COMMAND sh -c "\"$0\" \"$@\"; test $? -eq ${expected_exit}" $<TARGET_FILE:bikeofc> ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS cli)
endfunction()

bikeofc_cli_exit_test(CliPointOptions.ANumberIsNoChoice 2 model --model 1)
bikeofc_cli_exit_test(CliPointOptions.AChoiceIsTakenByName 0 model --model bdp --json)
bikeofc_cli_exit_test(CliPointOptions.AnOutOfRangeValueIsBadInput 2 model --speed-fraction -1)

add_test(NAME CliPointOptions.HelpShowsTheChoicesByName COMMAND bikeofc model --help)
set_tests_properties(CliPointOptions.HelpShowsTheChoicesByName PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "--model TEXT:\\{sdp,bdp\\}")
add_test(NAME CliPointOptions.AnOutOfRangeValueNamesTheOptionAndItsRange COMMAND bikeofc model --speed-fraction -1)
set_tests_properties(CliPointOptions.AnOutOfRangeValueNamesTheOptionAndItsRange PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "--speed-fraction: speed_fraction = -1: must be in \\(0, 10\\]")
