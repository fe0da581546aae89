# The cluttered-workspace benchmark gives the same results with 1 and 2 threads (docs/benchmark.md):
# runs impnav_clutter_bench on a few problems twice and compares results.csv without its last two
# columns (compute_s, per_step_us: measured times).
#   cmake -DBENCH=<impnav_clutter_bench> -DWORK_DIR=<dir> -P clutter_determinism.cmake
set(args --arms panda,ur5e --families bars,shelf --problems 1 --duration 3 --rrt-checks 20000 --no-pictures
  --methods impnav_whole_arm,impnav_tool_only,impnav_navigation,potential_field,rrt_connect)
foreach(t 1 2)
  file(REMOVE_RECURSE ${WORK_DIR}/t${t})
  execute_process(COMMAND ${BENCH} ${args} --threads ${t} --out ${WORK_DIR}/t${t}
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "impnav_clutter_bench --threads ${t} failed (${rc}): ${err}")
  endif()
  file(STRINGS ${WORK_DIR}/t${t}/results.csv lines)
  set(rows "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE ",[^,]*,[^,]*$" "" kept "${line}")
    list(APPEND rows "${kept}")
  endforeach()
  set(rows${t} "${rows}")
endforeach()
list(LENGTH rows1 n)
if(n LESS 21)  # header + 4 problems x 5 methods
  message(FATAL_ERROR "results.csv has only ${n} lines")
endif()
if(NOT rows1 STREQUAL rows2)
  foreach(a b IN ZIP_LISTS rows1 rows2)
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "1 and 2 threads differ:\n  ${a}\n  ${b}")
    endif()
  endforeach()
endif()
message(STATUS "clutter_determinism: ${n} lines identical for 1 and 2 threads")
