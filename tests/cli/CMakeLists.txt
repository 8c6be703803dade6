# The command line on bad input: a clear message and a non-zero exit, never a crash.
function(legik_cli_error name pattern)
  add_test(NAME cli.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "${pattern}" $<TARGET_FILE:legik> ${ARGN})
endfunction()
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
legik_cli_error(unknown_controller "unknown controller 'bogus'" walk --controller bogus --out ${_out})
legik_cli_error(negative_lambda "--lambda must be a finite number >= 0" walk --lambda -0.1 --out ${_out})
legik_cli_error(nan_lambda "--lambda must be a finite number >= 0" walk --lambda nan --out ${_out})
legik_cli_error(zero_cycles "--cycles must be at least 1" walk --cycles 0 --out ${_out})
legik_cli_error(unreachable_stride "beyond its reach" walk --stride 0.4 --out ${_out})
legik_cli_error(negative_stride "stride must be finite and > 0" walk --stride -0.05 --out ${_out})
legik_cli_error(nan_stride "stride must be finite" walk --stride nan --out ${_out})
legik_cli_error(zero_period "period must be finite and > 0" walk --period 0 --out ${_out})
legik_cli_error(huge_margin "impossible gait" walk --margin 0.2 --out ${_out})
legik_cli_error(missing_robot "robot" walk --robot /nonexistent.json --out ${_out})
legik_cli_error(unknown_option "--bogus" walk --bogus)
legik_cli_error(unknown_control "unknown control mode 'bogus'" walk --control bogus --out ${_out})
legik_cli_error(negative_joint_damping "torque joint damping must be finite and >= 0" walk --control torque --joint-damping -1 --out ${_out})
# Torque mode runs end to end (a table, the CSV); it does not yet finish the cycle standing
# (README, Torque control), so the command's exit is a fall, reported in one line.
add_test(NAME cli.walk_torque
         COMMAND sh -c "'$<TARGET_FILE:legik>' walk --control torque --cycles 1 --no-figures --no-physics-floor --out '${_out}/torque'; test -s '${_out}/torque/method3.csv'")
set_tests_properties(cli.walk_torque PROPERTIES PASS_REGULAR_EXPRESSION "torque control.*planned contact|infeasible planned forces" TIMEOUT 600)
add_test(NAME cli.kinematics_demo COMMAND $<TARGET_FILE:legik> kinematics)
set_tests_properties(cli.kinematics_demo PROPERTIES PASS_REGULAR_EXPRESSION "COG")

# Offscreen rendering works headless (EGL or OSMesa) and ffmpeg writes the clip and the still.
add_test(NAME cli.video
         COMMAND sh -c "rm -f '${_out}/v.mp4' '${_out}/v.png' && '$<TARGET_FILE:legik>' walk --cycles 1 --no-figures --no-physics-floor --out '${_out}' --video '${_out}/v.mp4' && test -s '${_out}/v.mp4' && test -s '${_out}/v.png'")
set_tests_properties(cli.video PROPERTIES TIMEOUT 600)
