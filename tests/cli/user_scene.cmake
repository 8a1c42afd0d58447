# A user's own impact (configs/examples/sphere_al6061.json: a steel sphere at 400 m/s on a clamped
# 3 mm Al 6061-T6 plate with the published Johnson–Cook damage constants, D1 = −0.77), as a study
# over three resolutions: every run warns at input of the failure strain that goes negative above
# a triaxiality of 1.35, keeps D ≤ 1 (it reached 5.0e9 before D was bounded), and the study
# reports a convergence verdict for the residual velocity (DIR/convergence.csv).
# Run by ctest as: cmake -DCSPH=… -DSRC=… -DWORK=… -P user_scene.cmake
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CSPH} study ${SRC}/configs/examples/sphere_al6061.json --quiet --out ${WORK}
                        --vary resolution.h=1.2e-3,8.5e-4,6e-4
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "study of the user's scene failed (${rc}): ${err}")
endif()
foreach(run run_000 run_001 run_002)
  file(READ ${WORK}/${run}/summary.json summary)
  string(JSON status GET "${summary}" status)
  string(FIND "${summary}" "materials.al6061.fracture: the Johnson-Cook failure strain" wpos)
  string(FIND "${summary}" "above a triaxiality sigma* = 1.35" tpos)
  if(NOT status STREQUAL "completed" OR wpos EQUAL -1 OR tpos EQUAL -1)
    message(SEND_ERROR "${run}: expected a completed run warning of its negative failure strain at 1.35, got ${status}")
  endif()
  # max_damage over the history rows: at most 1.
  file(STRINGS ${WORK}/${run}/history.csv rows)
  list(GET rows 0 header)
  string(REPLACE "," ";" cols "${header}")
  list(FIND cols max_damage k)
  list(REMOVE_AT rows 0)
  foreach(row ${rows})
    string(REPLACE "," ";" cells "${row}")
    list(GET cells ${k} d)
    if(d GREATER 1.0)
      message(SEND_ERROR "${run}: max_damage ${d} > 1")
      break()
    endif()
  endforeach()
endforeach()
file(STRINGS ${WORK}/convergence.csv conv)
set(found FALSE)
foreach(line ${conv})
  if(line MATCHES "residual_velocity" AND (line MATCHES ",converged" OR line MATCHES "not converged"))
    set(found TRUE)
    message(STATUS "ok   convergence of the residual velocity: ${line}")
  endif()
endforeach()
if(NOT found)
  message(SEND_ERROR "convergence.csv has no verdict for residual_velocity:\n${conv}")
endif()
