# CLI checks: every bad scene in bad/ exits 2 with a message naming the file, the key path and
# what was expected, and writes nothing. Each bad/*.json starts with a line
#   // expect: <text the error message must contain>
# which is stripped before the file is handed to csph (JSON has no comments).
# Run by ctest as: cmake -DCSPH=… -DSRC=… -DWORK=… -DRENDER=ON|OFF -P cli_tests.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(GLOB cases ${SRC}/tests/cli/bad/*.json)
set(failures 0)
set(count 0)

function(check_refused name scene_file expect extra_args)
  set(out ${WORK}/out_${name})
  execute_process(COMMAND ${CSPH} run ${scene_file} --out ${out} --quiet ${extra_args}
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE sout)
  set(ok TRUE)
  if(NOT rc EQUAL 2)
    message(SEND_ERROR "${name}: expected exit code 2, got '${rc}'\n${err}")
    set(ok FALSE)
  endif()
  string(FIND "${err}" "${expect}" pos)
  if(pos EQUAL -1)
    message(SEND_ERROR "${name}: message lacks '${expect}':\n${err}")
    set(ok FALSE)
  endif()
  get_filename_component(fname ${scene_file} NAME)
  string(FIND "${err}" "${fname}" fpos)
  if(fpos EQUAL -1)
    message(SEND_ERROR "${name}: message does not name the file ${fname}:\n${err}")
    set(ok FALSE)
  endif()
  if(EXISTS ${out})
    message(SEND_ERROR "${name}: wrote ${out} although the scene was refused")
    set(ok FALSE)
  endif()
  if(ok)
    message(STATUS "ok   ${name}: ${err}")
  endif()
endfunction()

foreach(case ${cases})
  get_filename_component(name ${case} NAME_WE)
  file(READ ${case} text)
  string(REGEX MATCH "^// expect: ([^\n]*)\n" _ "${text}")
  set(expect "${CMAKE_MATCH_1}")
  string(REGEX REPLACE "^//[^\n]*\n" "" body "${text}")
  set(scene ${WORK}/${name}.json)
  file(WRITE ${scene} "${body}")
  # max_steps guards the suite's time should a bad scene ever be accepted by mistake.
  check_refused(${name} ${scene} "${expect}" "--set;time.max_steps=2")
  math(EXPR count "${count} + 1")
endforeach()

# A missing file, and --set to a key the program does not know.
check_refused(missing_file ${WORK}/no_such_scene.json "no such file" "")
check_refused(set_unknown_key ${SRC}/configs/rod_impact.json "resolution.hh" "--set;resolution.hh=1")
check_refused(set_bad_json ${SRC}/configs/rod_impact.json "expected a JSON value" "--set;contact.method=csph")
check_refused(set_bad_index ${SRC}/configs/rod_impact.json "bodies.7" "--set;bodies.7.velocity=[0,1]")
# A combination refused: the colour potential has no friction (a scene that sets both).
check_refused(colour_potential_friction ${SRC}/configs/rod_anvil.json
              "contact.friction: expected 0 with contact.formulation \"colour_potential\""
              "--set;contact.formulation=\"colour_potential\";--set;contact.friction=0.2;--set;time.max_steps=2")
math(EXPR count "${count} + 5")

# A file nested 200,000 levels deep (it crashed the reader's recursive steps once) and one over
# the 16 MiB a scene may have.
string(REPEAT "[" 200000 open)
string(REPEAT "]" 200000 close)
file(WRITE ${WORK}/very_deep.json "{\"name\": ${open}${close}}")
check_refused(very_deep ${WORK}/very_deep.json "expected JSON nested at most 64 levels deep" "")
string(REPEAT "                                                                " 16384 kb)  # 1 MiB
string(REPEAT "${kb}" 17 pad)
file(WRITE ${WORK}/huge.json "{${pad}}")
check_refused(huge ${WORK}/huge.json "expected a scene file of at most 16 MiB" "")
file(REMOVE ${WORK}/huge.json)
math(EXPR count "${count} + 2")

# A tensile test through `csph run` (tests/cli/scenes/pulled_bar.json: prescribed_velocity grips
# at ±5 m/s on a bar at rest): it completes with its energy balance closed, the grips' work
# counted (before energy.grip_work_J it stopped "unstable" at 1 µs, "total energy changed by
# 787 %"). Tolerance: 1 % at every history row, the bound a stable run keeps (docs/stability.md;
# measured 2.3e-4 at most, 4e-6 at the end); the grips must have put in more than the initial
# energy (measured 46 times it), or the test would not test their term.
# run_summary(NAME SCENE): runs SCENE into WORK/NAME; sets NAME_rc, NAME_err (stderr) and
# NAME_summary (summary.json's text, empty when the run wrote none: an error is reported).
function(run_summary name scene)
  execute_process(COMMAND ${CSPH} run ${scene} --out ${WORK}/${name} --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
  set(summary "")
  if(EXISTS ${WORK}/${name}/summary.json)
    file(READ ${WORK}/${name}/summary.json summary)
  else()
    message(SEND_ERROR "${name}: no summary.json (${rc}): ${err}")
  endif()
  set(${name}_rc ${rc} PARENT_SCOPE)
  set(${name}_err "${err}" PARENT_SCOPE)
  set(${name}_summary "${summary}" PARENT_SCOPE)
endfunction()

run_summary(pulled_bar ${SRC}/tests/cli/scenes/pulled_bar.json)
if(NOT pulled_bar_summary STREQUAL "")
  string(JSON pb_status GET "${pulled_bar_summary}" status)
  string(JSON pb_err GET "${pulled_bar_summary}" energy max_relative_error)
  string(JSON pb_grip GET "${pulled_bar_summary}" energy grip_work_J)
  string(JSON pb_e0 GET "${pulled_bar_summary}" energy initial_J)
  if(NOT pulled_bar_rc EQUAL 0 OR NOT pb_status STREQUAL "completed" OR pb_err GREATER_EQUAL 0.01 OR
     NOT pb_grip GREATER pb_e0)
    message(SEND_ERROR "pulled bar: expected a completed run with its energy closed to 1 % and the grips' work "
                       "above the initial energy, got rc ${pulled_bar_rc}, status ${pb_status}, max_relative_error "
                       "${pb_err}, grip work ${pb_grip} J, initial ${pb_e0} J: ${pulled_bar_err}")
  else()
    message(STATUS "ok   pulled bar: energy error ${pb_err} at most, grips' work ${pb_grip} J (initial ${pb_e0} J)")
  endif()
endif()

# A contact that creates energy warns and counts (tests/cli/scenes/pressed_slide.json: the
# signed gap under a pressed frictionless slide). The springs' energy is measured from the
# springs, so what the contact gave the bodies beyond them and its dashpot shows: measured
# 57.3 J created, 1.14 % of the initial energy, relative_error 1.17 % (it read 1e-4 when the
# springs' energy was inferred from the balance). The colour potential on the same slide:
# -0.45 J (tests/cases/contact_test.cpp). Checked: the warning names the formulation, and the
# created share past 1 % is in relative_error.
run_summary(pressed_slide ${SRC}/tests/cli/scenes/pressed_slide.json)
if(NOT pressed_slide_summary STREQUAL "")
  string(JSON sl_created GET "${pressed_slide_summary}" energy created_relative)
  string(JSON sl_err GET "${pressed_slide_summary}" energy relative_error)
  string(FIND "${pressed_slide_err}" "the contact created energy" wpos)
  string(FIND "${pressed_slide_err}" "contact.formulation \"signed_gap\"" fpos)
  if(NOT pressed_slide_rc EQUAL 0 OR wpos EQUAL -1 OR fpos EQUAL -1 OR NOT sl_created GREATER 0.01 OR
     sl_err LESS sl_created)
    message(SEND_ERROR "pressed slide: expected a warning of the energy the contact created, naming "
                       "\"signed_gap\", and relative_error to count it; got rc ${pressed_slide_rc}, created "
                       "${sl_created}, relative_error ${sl_err}: ${pressed_slide_err}")
  else()
    message(STATUS "ok   pressed slide: created ${sl_created} of the initial energy, relative_error ${sl_err}")
  endif()
endif()

# Restart: a directory without checkpoints, and --set of a key a restart may not change.
set(rdir ${WORK}/restart_src)
execute_process(COMMAND ${CSPH} run ${SRC}/configs/rod_impact.json --out ${rdir} --quiet
                        --set resolution.h=8e-4 --set time.max_steps=10 --set output.checkpoint_every_steps=5
                        --set output.render.enabled=false --set output.history_interval_s=1e-12
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "restart set-up run failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CSPH} run --restart ${rdir} --quiet --set resolution.h=1e-4
                RESULT_VARIABLE rc ERROR_VARIABLE err)
string(FIND "${err}" "resolution.h: expected time.end_s" pos)
if(NOT rc EQUAL 2 OR pos EQUAL -1)
  message(SEND_ERROR "restart --set resolution.h: expected exit 2 naming the key, got ${rc}: ${err}")
endif()
# ... and a restart that continues it (10 → 20 steps), appending to its history: the header,
# the row at t = 0 and one a step.
execute_process(COMMAND ${CSPH} run --restart ${rdir} --quiet --set time.max_steps=20
                RESULT_VARIABLE rc ERROR_VARIABLE err)
file(STRINGS ${rdir}/history.csv rows)
list(LENGTH rows nrows)
file(READ ${rdir}/summary.json summary)
string(FIND "${summary}" "\"steps\": 20" pos)
if(NOT rc EQUAL 0 OR pos EQUAL -1 OR NOT nrows EQUAL 22)
  message(SEND_ERROR "restart of a finished run to 20 steps failed (${rc}, ${nrows} history rows): ${err}")
endif()
file(MAKE_DIRECTORY ${WORK}/no_checkpoints)
execute_process(COMMAND ${CSPH} run --restart ${WORK}/no_checkpoints --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
string(FIND "${err}" "no checkpoint to restart from" pos)
if(rc EQUAL 0 OR pos EQUAL -1)
  message(SEND_ERROR "restart without checkpoints: expected a refusal, got ${rc}: ${err}")
endif()

# Outputs that cannot be written are a clear error (exit 4), not a crash: a path under a
# regular file, and a file-size limit that a frame exceeds (writes fail with EFBIG).
file(WRITE ${WORK}/a_file.txt "not a directory")
execute_process(COMMAND ${CSPH} run ${SRC}/configs/rod_impact.json --out ${WORK}/a_file.txt/sub --quiet
                        --set time.max_steps=2
                RESULT_VARIABLE rc ERROR_VARIABLE err)
string(FIND "${err}" "cannot create the output directory" pos)
if(NOT rc EQUAL 4 OR pos EQUAL -1)
  message(SEND_ERROR "unwritable output directory: expected exit 4 and a message, got ${rc}: ${err}")
endif()
execute_process(COMMAND sh -c "ulimit -f 64; exec \"$0\" run \"$1\" --out \"$2\" --quiet --set resolution.h=4e-4 --set time.max_steps=5 --set output.render.enabled=false"
                        ${CSPH} ${SRC}/configs/rod_impact.json ${WORK}/full_disk
                RESULT_VARIABLE rc ERROR_VARIABLE err)
string(FIND "${err}" "File too large" pos)
if(NOT rc EQUAL 4 OR pos EQUAL -1)
  message(SEND_ERROR "file-size limit: expected exit 4 naming the error, got ${rc}: ${err}")
else()
  message(STATUS "ok   full disk: ${err}")
endif()

# A non-empty output directory is refused without --overwrite (exit 4, nothing replaced).
file(MAKE_DIRECTORY ${WORK}/nonempty)
file(WRITE ${WORK}/nonempty/mine.txt "user data")
execute_process(COMMAND ${CSPH} run ${SRC}/configs/rod_impact.json --out ${WORK}/nonempty --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT EXISTS ${WORK}/nonempty/mine.txt)
  message(SEND_ERROR "non-empty output directory: expected a refusal, got rc=${rc}: ${err}")
endif()
string(FIND "${err}" "--overwrite" pos)
if(pos EQUAL -1)
  message(SEND_ERROR "non-empty output directory: message should mention --overwrite: ${err}")
endif()

# Hostile run directories: truncated, empty, wrong-kind, outside-pointing and enormous files.
include(${CMAKE_CURRENT_LIST_DIR}/hostile_dirs.cmake)

# One writer per directory, with two processes (the lock, a kill -9, a stale lock file).
execute_process(COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/two_writers.sh ${CSPH} ${SRC}/configs/rod_impact.json
                        ${WORK} ${RENDER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "two writers (${rc}):\n${out}${err}")
else()
  message(STATUS "${out}")
endif()

# --help explains every option.
execute_process(COMMAND ${CSPH} run --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
foreach(opt --out --set --quiet --overwrite)
  string(FIND "${help}" "${opt}" pos)
  if(pos EQUAL -1)
    message(SEND_ERROR "csph run --help does not mention ${opt}")
  endif()
endforeach()
# csph bench --roofline and --scaling on a tiny rod: exit 0 and every figure's label printed
# (the figures themselves are machine-dependent: nothing about speed is checked).
function(check_bench name labels)
  execute_process(COMMAND ${CSPH} bench ${SRC}/configs/rod_impact.json --threads 1 ${ARGN}
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(SEND_ERROR "bench ${name}: expected exit code 0, got '${rc}'\n${out}\n${err}")
    return()
  endif()
  foreach(label ${labels})
    string(FIND "${out}" "${label}" pos)
    if(pos EQUAL -1)
      message(SEND_ERROR "bench ${name}: output lacks '${label}':\n${out}")
    endif()
  endforeach()
  message(STATUS "ok   bench ${name}")
endfunction()
check_bench(roofline "measured peak;scalar GFLOP/s;particle-steps/s;pairs/s;flops/pair;GFLOP/s;peak share;bytes/particle;peak RSS;phases;neighbours;continuum;contact;summary"
            --roofline --steps 3 --set resolution.h=8e-4)
check_bench(scaling "fitted exponents;time a step;list rebuild;frame written;bytes (accounted);resident set;wrote"
            --scaling --min-particles 200 --max-particles 700 --seconds 0.01 --steps 3 --csv ${WORK}/scaling.csv)
if(EXISTS ${WORK}/scaling.csv)
  file(STRINGS ${WORK}/scaling.csv rows)
  list(LENGTH rows nrows)
  list(GET rows 0 header)
  if(NOT nrows GREATER 1 OR NOT header MATCHES "^particles,.*ms_per_step.*bytes_per_particle")
    message(SEND_ERROR "bench scaling: ${WORK}/scaling.csv has no table (${nrows} lines): ${header}")
  endif()
else()
  message(SEND_ERROR "bench scaling: no ${WORK}/scaling.csv written")
endif()

message(STATUS "cli: ${count} refused-input cases checked")
