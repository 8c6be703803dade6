# The command line on bad input: a clear message and a non-zero exit, never a crash.
function(legik_cli_error name pattern)
  add_test(NAME cli.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "${pattern}" $<TARGET_FILE:legik> ${ARGN})
endfunction()
# Every test runs in a fresh scratch directory below $TMPDIR (expect_error.sh, in_scratch.sh) and
# writes its outputs there, under the relative path `out`.
set(_out out)
set(_scratch ${CMAKE_CURRENT_SOURCE_DIR}/in_scratch.sh)
legik_cli_error(unknown_controller "unknown controller 'bogus'" walk --controller bogus --out ${_out})
legik_cli_error(negative_lambda "--lambda must be a finite number >= 0" walk --lambda -0.1 --out ${_out})
legik_cli_error(nan_lambda "--lambda must be a finite number >= 0" walk --lambda nan --out ${_out})
legik_cli_error(zero_cycles "--cycles must be at least 1" walk --cycles 0 --out ${_out})
legik_cli_error(unreachable_stride "beyond its reach" walk --stride 0.4 --out ${_out})
legik_cli_error(negative_stride "stride must be finite and > 0" walk --stride -0.05 --out ${_out})
legik_cli_error(nan_stride "stride must be finite" walk --stride nan --out ${_out})
legik_cli_error(zero_period "period must be finite and > 0" walk --period 0 --out ${_out})
legik_cli_error(huge_margin "impossible gait" walk --margin 0.2 --out ${_out})
# Finite but absurd values: refused before simulating (no std::bad_alloc, no walk that falls).
legik_cli_error(too_many_cycles "beyond the 1 GiB a walk log may take" compare --cycles 100000000 --out ${_out})
legik_cli_error(unresolvable_period "a swing needs at least 10" walk --period 1e-9 --out ${_out})
legik_cli_error(huge_period "period 1e+308 s is beyond" walk --period 1e308 --out ${_out})
legik_cli_error(huge_lift "lift_height 1e+308 m is beyond" walk --lift 1e308 --out ${_out})
legik_cli_error(unreachable_lift "impossible gait: a lift of 0.4 m" walk --lift 0.4 --out ${_out})
legik_cli_error(huge_stride "stride 1e+308 m is beyond" walk --stride 1e308 --out ${_out})
legik_cli_error(huge_margin_absurd "stability_margin 1e+308 m is beyond" walk --margin 1e308 --out ${_out})
legik_cli_error(huge_lambda "--lambda must be at most 1e3" walk --lambda 1e308 --out ${_out})
legik_cli_error(missing_robot "robot" walk --robot /nonexistent.json --out ${_out})
legik_cli_error(unknown_option "--bogus" walk --bogus)
legik_cli_error(unknown_control "unknown control mode 'bogus'" walk --control bogus --out ${_out})
legik_cli_error(negative_knee_guard "knee guard's margin, stiffness and damping must be finite and >= 0" walk --control torque --knee-guard -1 --out ${_out})
legik_cli_error(negative_joint_damping "torque joint damping must be finite and >= 0" walk --control torque --joint-damping -1 --out ${_out})
legik_cli_error(unknown_terrain "unknown terrain board 'moon'" walk --terrain moon --out ${_out})
legik_cli_error(map_error_without_terrain "--map-error needs --terrain" walk --map-error 0.01 --out ${_out})
legik_cli_error(negative_map_error "--map-error must be in" walk --terrain rocks --map-error -0.01 --out ${_out})
legik_cli_error(unknown_board_file "unknown terrain board" terrain moon --out ${_out}/moon.terrain.json)
# `legik terrain` writes a board that `walk --terrain FILE` reads back (a bad copy fails here).
add_test(NAME cli.terrain_file_round_trip
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' terrain rocks --seed 3 --out '${_out}/rocks3.terrain.json' && '$<TARGET_FILE:legik>' walk --terrain '${_out}/rocks3.terrain.json' --cycles 1 --no-figures --no-physics-floor --out '${_out}/rocks3'")
set_tests_properties(cli.terrain_file_round_trip PROPERTIES PASS_REGULAR_EXPRESSION "terrain .*rocks3.terrain.json" TIMEOUT 600)
# A terrain file's friction is the walk's ground friction (a 2 x 2 grid: the flat floor).
add_test(NAME cli.terrain_file_friction
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' walk --terrain '${CMAKE_CURRENT_SOURCE_DIR}/icy.terrain.json' --cycles 1 --no-figures --no-physics-floor --out '${_out}/icy'; true")
set_tests_properties(cli.terrain_file_friction PROPERTIES PASS_REGULAR_EXPRESSION "icy.terrain.json, ground friction 0.05" TIMEOUT 600)
add_test(NAME cli.friction_option_overrides_terrain_file
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' walk --terrain '${CMAKE_CURRENT_SOURCE_DIR}/icy.terrain.json' --friction 0.9 --cycles 1 --no-figures --no-physics-floor --out '${_out}/icy09'; true")
set_tests_properties(cli.friction_option_overrides_terrain_file PROPERTIES PASS_REGULAR_EXPRESSION "ground friction 0.9" TIMEOUT 600)
# Torque mode runs end to end (a table, the CSV); it does not yet finish the cycle standing
# (docs/torque-control.md), so the command's exit is a fall, reported in one line.
add_test(NAME cli.walk_torque
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' walk --control torque --cycles 1 --no-figures --no-physics-floor --out '${_out}/torque'; test -s '${_out}/torque/method3.csv'")
set_tests_properties(cli.walk_torque PROPERTIES PASS_REGULAR_EXPRESSION "torque control.*planned contact|infeasible planned forces" TIMEOUT 600)
add_test(NAME cli.kinematics_demo COMMAND $<TARGET_FILE:legik> kinematics)
set_tests_properties(cli.kinematics_demo PROPERTIES PASS_REGULAR_EXPRESSION "COG")

# Offscreen rendering works headless (EGL or OSMesa) and ffmpeg writes the clip and the still.
add_test(NAME cli.video
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' walk --cycles 1 --no-figures --no-physics-floor --out '${_out}' --video '${_out}/v.mp4' && test -s '${_out}/v.mp4' && test -s '${_out}/v.png'")
set_tests_properties(cli.video PROPERTIES TIMEOUT 600 LABELS long)

# A Drake-flavoured URDF (capsules, limits without effort, <frame> feet, drake: elements): the
# command warns once per kind of leniency on stderr, and the robot walks a cycle without falling.
set(_drakedog ${PROJECT_SOURCE_DIR}/robots/testbots/drakedog.robot.json)
add_test(NAME cli.drakedog_warnings COMMAND $<TARGET_FILE:legik> kinematics --robot ${_drakedog})
set_tests_properties(cli.drakedog_warnings PROPERTIES
  PASS_REGULAR_EXPRESSION "legik: warning: [^\n]*drakedog.urdf: <limit> without effort or velocity, taken as unlimited, in joints: 'fl_hip_roll'")
add_test(NAME cli.drakedog_walks
         COMMAND ${_scratch} $<TARGET_FILE:legik> walk --robot ${_drakedog} --cycles 1 --no-figures --no-physics-floor --out ${_out}/drakedog)
set_tests_properties(cli.drakedog_walks PROPERTIES TIMEOUT 600)

# Disturbances and the robustness study.
legik_cli_error(bad_push "--push takes T,FX,FY,DURATION" walk --push 1,2 --out ${_out})
legik_cli_error(nan_push "a push needs a finite start" walk --push 1,nan,0,0.1 --out ${_out})
legik_cli_error(bad_friction "--friction must be in (0, 10]" walk --friction 0 --out ${_out})
legik_cli_error(bad_reading "unknown --method2-swing 'bogus'" walk --method2-swing bogus --out ${_out})
add_test(NAME cli.walk_pushed COMMAND ${_scratch} $<TARGET_FILE:legik> walk --cycles 1 --push 2,6,-4,0.1 --no-figures --no-physics-floor --out ${_out}/pushed)
add_test(NAME cli.robustness_tiny
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' robustness --controllers method1 --directions 90 --iterations 1 --no-figures --out '${_out}/rob' && grep -q largest_dv_m_s '${_out}/rob/robustness.json'")
set_tests_properties(cli.robustness_tiny PROPERTIES LABELS long TIMEOUT 300)

# The speed sweep on a tiny grid: two walks in parallel, its table, CSV (one row per walk, the
# user guide's crawl walking) and JSON; and its bad input.
add_test(NAME cli.sweep_tiny
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' sweep --periods 2.5 --strides 0.08 --controllers method1 method3 --cycles 1 --no-figures --out '${_out}/sweep' && test $(grep -c '^crawl,servo,method[13],2.5,0.08,zmp,3.2,walks,' '${_out}/sweep/sweep.csv') -eq 2 && grep -q planned_speed_cm_s '${_out}/sweep/sweep.json'")
set_tests_properties(cli.sweep_tiny PROPERTIES TIMEOUT 300)
# --gaits: one table and one row per gait (issue 19), torque mode, the trot's default 0.6 s.
add_test(NAME cli.sweep_gaits
         COMMAND ${_scratch} sh -c "mkdir -p '${_out}' && '$<TARGET_FILE:legik>' sweep --gaits trot walking_trot --periods 0.6 --strides 0.08 --controllers method3 --controls torque --cycles 2 --no-figures --out '${_out}/sweep_gaits' > '${_out}/sweep_gaits.txt' && grep -q '^trot, method3, torque control' '${_out}/sweep_gaits.txt' && grep -q '^walking_trot, method3, torque control' '${_out}/sweep_gaits.txt' && test $(grep -c '^trot,torque,method3,0.6,0.08,zmp,' '${_out}/sweep_gaits/sweep.csv') -eq 1 && test $(grep -c '^walking_trot,torque,method3,0.6,0.08,zmp,' '${_out}/sweep_gaits/sweep.csv') -eq 1")
set_tests_properties(cli.sweep_gaits PROPERTIES TIMEOUT 300)
legik_cli_error(sweep_bad_gait "sweep: unknown gait 'bogus' in --gaits" sweep --gaits trot bogus --out ${_out})
legik_cli_error(sweep_bad_controller "unknown controller 'bogus'" sweep --controllers bogus --out ${_out})
legik_cli_error(sweep_bad_threads "--threads must be >= 0" sweep --threads -1 --out ${_out})
legik_cli_error(bad_feedforward "unknown servo feed-forward 'bogus'" walk --feedforward bogus --out ${_out})
legik_cli_error(bad_cog_plan "unknown COG plan 'bogus'" walk --cog-plan bogus --out ${_out})
legik_cli_error(bad_swing_fraction "swing_fraction must be in" walk --swing-fraction 1.5 --out ${_out})

# `legik describe`: a description written from a URDF alone, which the other commands read
# unchanged (docs/describe.md); the exit code decides (each step's output is checked by grep).
set(_littledog_urdf ${PROJECT_SOURCE_DIR}/robots/littledog/littledog.urdf)
add_test(NAME cli.describe_littledog
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' describe '${_littledog_urdf}' --out out/littledog.robot.json > report.txt && cat report.txt && grep -q \"knee 'fl_knee'\" report.txt && grep -q 'wrote out/littledog.robot.json' report.txt && grep -q '\"urdf\": \"' out/littledog.robot.json && '$<TARGET_FILE:legik>' kinematics --robot out/littledog.robot.json")
# The generated description walks a cycle in both control modes (longdog: twice LittleDog's mass).
add_test(NAME cli.describe_then_walk
         COMMAND ${_scratch} sh -c "'$<TARGET_FILE:legik>' describe '${PROJECT_SOURCE_DIR}/robots/testbots/longdog.urdf' --out out/longdog.robot.json && '$<TARGET_FILE:legik>' walk --robot out/longdog.robot.json --cycles 1 --no-figures --no-physics-floor --out out/servo && '$<TARGET_FILE:legik>' walk --robot out/longdog.robot.json --control torque --cycles 1 --no-figures --no-physics-floor --out out/torque")
set_tests_properties(cli.describe_then_walk PROPERTIES TIMEOUT 600)
legik_cli_error(describe_no_legs "no_legs.urdf: no legs: no chain of movable joints from the base reaches below it"
                describe ${CMAKE_CURRENT_SOURCE_DIR}/no_legs.urdf --out ${_out}/x.robot.json)
legik_cli_error(describe_two_legs "2 legs found: a description needs at least three"
                describe ${CMAKE_CURRENT_SOURCE_DIR}/two_legs.urdf --out ${_out}/x.robot.json)
legik_cli_error(describe_missing_urdf "File does not exist" describe /nonexistent.urdf)
add_test(NAME cli.describe_keeps_an_existing_file
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "out/x.robot.json exists: pass --force to overwrite it" sh -c "'$<TARGET_FILE:legik>' describe '${_littledog_urdf}' --out out/x.robot.json > /dev/null && '$<TARGET_FILE:legik>' describe '${_littledog_urdf}' --out out/x.robot.json")

# `legik view` (docs/viewer.md). Without a display: one line and a non-zero exit.
add_test(NAME cli.view_without_display
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "view: no display to open a window on"
                 env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:legik> view --exit-at 0.1)
# The window tests run on a virtual display of their own (under_xvfb.sh: xvfb-run, or skipped
# when it is absent), one at a time (xvfb-run -a picks a free display number, racily), and press
# their keys by script (--keys: the path the window's key callback takes).
set(_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/under_xvfb.sh)
set(_check "/usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_view.py'")
function(legik_view_test name)
  add_test(NAME cli.${name} COMMAND ${_xvfb} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb TIMEOUT 300)
endfunction()
set(_view "'$<TARGET_FILE:legik>' view --window 640x400 --speed 64")
# Without xvfb-run the wrapper skips (exit 77) with a message saying why.
add_test(NAME cli.view_tests_skip_without_xvfb
         COMMAND /bin/sh -c "out=$(PATH=/nonexistent /bin/sh '${_xvfb}' true); rc=$?; echo \"$out\"; test $rc -eq 77 && echo \"$out\" | grep -q 'SKIPPED: xvfb-run is not installed'")
# The window opens and draws the robot where the camera projects it (the frame against the same
# frame without the robot's geoms).
legik_view_test(view_draws_the_robot sh -c "mkdir out && ${_view} --exit-at 1 --screenshot out/shot && ${_check} screenshot out/shot")
legik_view_test(view_draws_the_hexapod_in_torque_mode_on_steps
  sh -c "mkdir out && ${_view} --robot ${PROJECT_SOURCE_DIR}/robots/testbots/hexapod.robot.json --control torque --terrain steps --exit-at 1 --screenshot out/shot && ${_check} screenshot out/shot")
# The keys reach the walk's command exactly (the arrows; presses beyond the gait's limit stop at
# it), stop it (s), shove (p), pause it (space: a scripted pause lasts until the script's next
# key, and after its last one ends the run) and restart (r); and the robot turns left on q.
legik_view_test(view_keys_set_the_command
  sh -c "mkdir out && ${_view} --keys 0.5:up,1:left,1.5:p --exit-at 2 --report out/r.json && ${_check} keys out/r.json steps_vx=1,steps_vy=1,shoves=1")
legik_view_test(view_keys_stop_at_the_gaits_limit
  sh -c "mkdir out && ${_view} --keys 0.5:up,0.5:up,0.5:up,0.5:up,0.5:up --exit-at 1 --report out/r.json && ${_check} keys out/r.json limit_vx=1")
legik_view_test(view_stop_key_zeroes_the_command
  sh -c "mkdir out && ${_view} --keys 0.5:up,0.5:left,3:s --exit-at 4 --report out/r.json && ${_check} keys out/r.json stop=1")
legik_view_test(view_pause_key
  sh -c "mkdir out && ${_view} --keys 1:space,1:left,1:space,2:space --exit-at 5 --report out/r.json && ${_check} keys out/r.json steps_vy=1,paused_at=2")
legik_view_test(view_restart_key
  sh -c "mkdir out && ${_view} --keys 0.5:up,1:r --exit-at 1.2 --report out/r.json && ${_check} keys out/r.json restarts=1")
legik_view_test(view_turn_key_turns_the_robot
  sh -c "mkdir out && ${_view} --keys 0.5:q --exit-at 12 --report out/r.json && ${_check} keys out/r.json steps_wz=1,turned_left=0.5")
# The keys steer the walk `legik walk` runs: given the commands they sent as a --command timeline,
# it walks the viewer's walk tick for tick (the same last sample).
legik_view_test(view_keys_steer_as_a_command_timeline
  sh -c "mkdir out && ${_view} --keys 0.5:q,1.5:up,2:left,2:left --exit-at 3 --report out/r.json && ${_check} timeline '$<TARGET_FILE:legik>' out/r.json")
# Every robot that walks, every controller, both control modes and a terrain: a second of walking
# drawn. LittleDog with method 3 in servo mode is the tests' above.
# (The flat-soled biped does not walk yet: docs/testbots.md.)
foreach(_case IN ITEMS "trotbot;--control;torque" "drakedog;--controller;method2" "longdog;--controller;adaptive"
                       "hexapod;--terrain;rocks")
  list(GET _case 0 _bot)
  list(SUBLIST _case 1 -1 _extra)
  list(JOIN _extra " " _extra)
  legik_view_test(view_runs_${_bot}
    sh -c "mkdir out && ${_view} --robot ${PROJECT_SOURCE_DIR}/robots/testbots/${_bot}.robot.json ${_extra} --exit-at 1 --report out/r.json && ${_check} ran out/r.json 1")
endforeach()
