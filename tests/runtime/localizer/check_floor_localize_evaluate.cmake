# floor-localize evaluate on simulated walks through a freshly built office bundle (cmake -P):
# the tables have a row per walk and track, the pooled rows and the error budget; the JSON parses
# and agrees with itself; --threads 1 and 2 give the same bytes; the plots are written; a walk
# without ground truth is listed as such; bad inputs fail naming the file.
# Variables: FLOOR_LOCALIZE, MAPCOMPILER, SOURCE_DIR, OUT_DIR; EMULATOR (optional: what runs the program, e.g. qemu-i386).

set(FLOOR_LOCALIZE ${EMULATOR} ${FLOOR_LOCALIZE})

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${MAPCOMPILER} build ${SOURCE_DIR}/samples/office/office.floorplan.json -o ${OUT_DIR}/office.floorbundle
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "mapcompiler build exited with ${code}")
endif()
set(bundle ${OUT_DIR}/office.floorbundle)

foreach(seed 3 4)
    execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${bundle} --waypoints ${SOURCE_DIR}/tests/runtime/simulation/office.waypoints
                            --seed ${seed} -o ${OUT_DIR}/walk-${seed}.log
                    RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "floor-localize simulate --seed ${seed}: exit ${code}\n${err}")
    endif()
endforeach()
# The same walk without its ground truth.
file(READ ${OUT_DIR}/walk-4.log text)
string(REGEX REPLACE "[0-9]+ TRUTH [^\n]*\n" "" text "${text}")
file(WRITE ${OUT_DIR}/no-truth.log "${text}")

set(logs ${OUT_DIR}/walk-3.log ${OUT_DIR}/walk-4.log ${OUT_DIR}/no-truth.log)
set(common --bundle ${bundle} --particles 1000 --seed 2 --smooth fixed-lag --lag 5)
foreach(threads 1 2)
    execute_process(COMMAND ${FLOOR_LOCALIZE} evaluate ${common} --threads ${threads} --json ${OUT_DIR}/eval-${threads}.json
                            --plots ${OUT_DIR}/plots-${threads} ${logs}
                    RESULT_VARIABLE code OUTPUT_VARIABLE out_${threads} ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "floor-localize evaluate --threads ${threads}: exit ${code}\n${out_${threads}}\n${err}")
    endif()
endforeach()
set(out "${out_1}")
message(STATUS "floor-localize evaluate output:\n${out}")
if(NOT out_1 STREQUAL out_2)
    message(FATAL_ERROR "floor-localize evaluate: the tables differ between --threads 1 and 2")
endif()
file(SHA256 ${OUT_DIR}/eval-1.json hash_1)
file(SHA256 ${OUT_DIR}/eval-2.json hash_2)
if(NOT hash_1 STREQUAL hash_2)
    message(FATAL_ERROR "floor-localize evaluate: the JSON differs between --threads 1 and 2")
endif()

# The text: a real-time and a smoothed row per walk with truth, "no truth" for the other, the
# pooled rows and the error budget.
set(number "[0-9]+\\.[0-9]+")
foreach(walk walk-3.log walk-4.log)
    if(NOT out MATCHES "\n${walk} +rt +${number} +[1-9][0-9]* +${number} +${number} +${number} +${number} +${number} +${number}\\*? +${number}\n +sm +${number}")
        message(FATAL_ERROR "floor-localize evaluate: no real-time and smoothed rows for ${walk}")
    endif()
endforeach()
foreach(pattern "\nno-truth.log +no truth" "pooled over the 2 walks with scored truth points" "\nreal time +[1-9][0-9]* +${number}"
                "\nsmoothed +[1-9][0-9]* +${number}" "\nWi-Fi alone +[1-9][0-9]* +${number}" "\nfilter, real time +[1-9]"
                "\nfilter, smoothed +[1-9]" "dead reckoning alone from the true start [^\n]*medians over 2 walks"
                "drift ${number} m per 100 m walked")
    if(NOT out MATCHES "${pattern}")
        message(FATAL_ERROR "floor-localize evaluate: the output lacks '${pattern}'")
    endif()
endforeach()

# The JSON: three walks in argument order, the pooled points are the walks' points.
file(READ ${OUT_DIR}/eval-1.json json)
string(JSON walks LENGTH "${json}" walks)
string(JSON status_0 GET "${json}" walks 0 status)
string(JSON status_2 GET "${json}" walks 2 status)
string(JSON name_1 GET "${json}" walks 1 name)
if(NOT walks EQUAL 3 OR NOT status_0 STREQUAL "ok" OR NOT status_2 STREQUAL "no truth" OR NOT name_1 STREQUAL "walk-4.log")
    message(FATAL_ERROR "floor-localize evaluate JSON: walks ${walks}, statuses ${status_0} / ${status_2}, second ${name_1}")
endif()
set(sum 0)
foreach(i 0 1)
    string(JSON points GET "${json}" walks ${i} real_time points)
    string(JSON smoothed_points GET "${json}" walks ${i} smoothed points)
    string(JSON wifi_points GET "${json}" walks ${i} wifi_alone points)
    string(JSON drift GET "${json}" walks ${i} dead_reckoning final_error_per_100m)
    string(JSON first_fix GET "${json}" walks ${i} real_time first_fix_or_duration_s)
    if(points LESS 10 OR NOT smoothed_points EQUAL points OR wifi_points LESS 10 OR NOT drift MATCHES "^${number}$"
       OR NOT first_fix MATCHES "^${number}$")
        message(FATAL_ERROR "floor-localize evaluate JSON walk ${i}: ${points} points, ${smoothed_points} smoothed, "
                            "${wifi_points} Wi-Fi alone, drift ${drift}, first fix ${first_fix}")
    endif()
    math(EXPR sum "${sum} + ${points}")
endforeach()
string(JSON pooled_walks GET "${json}" pooled real_time walks)
string(JSON pooled_points GET "${json}" pooled real_time points)
string(JSON ipin GET "${json}" pooled real_time ipin_score_m)
string(JSON pdr_walks GET "${json}" pooled dead_reckoning walks)
if(NOT pooled_walks EQUAL 2 OR NOT pooled_points EQUAL sum OR NOT ipin MATCHES "^${number}$" OR NOT pdr_walks EQUAL 2)
    message(FATAL_ERROR "floor-localize evaluate JSON pooled: ${pooled_walks} walks, ${pooled_points} points (walks: ${sum}), "
                        "IPIN ${ipin}, dead reckoning over ${pdr_walks} walks")
endif()

foreach(plot error-cdf.svg walk-walk-3.svg walk-walk-4.svg)
    if(NOT EXISTS ${OUT_DIR}/plots-1/${plot})
        message(FATAL_ERROR "floor-localize evaluate --plots did not write ${plot}")
    endif()
    file(SHA256 ${OUT_DIR}/plots-1/${plot} a)
    file(SHA256 ${OUT_DIR}/plots-2/${plot} b)
    if(NOT a STREQUAL b)
        message(FATAL_ERROR "floor-localize evaluate: ${plot} differs between --threads 1 and 2")
    endif()
endforeach()
file(GLOB leftovers ${OUT_DIR}/plots-1/*.partial ${OUT_DIR}/*.partial)
if(EXISTS ${OUT_DIR}/plots-1/walk-no-truth.svg OR leftovers)
    message(FATAL_ERROR "floor-localize evaluate: a plot for the walk without truth, or temporary files: ${leftovers}")
endif()

# A known start runs too.
execute_process(COMMAND ${FLOOR_LOCALIZE} evaluate --bundle ${bundle} --particles 500 --start true ${OUT_DIR}/walk-3.log
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "start at the first ground-truth point" OR NOT out MATCHES "\nwalk-3.log +rt ")
    message(FATAL_ERROR "floor-localize evaluate --start true: exit ${code}\n${out}\n${err}")
endif()

# Bad inputs: each fails with a message naming the file, and writes no JSON.
file(WRITE ${OUT_DIR}/garbage.log "this is not a sensor log\n")
file(WRITE ${OUT_DIR}/floor-7.log "floor-sensor-log 1\n1000 ACC 0 0 9.81\n1500 TRUTH 10 5 7\n2000 ACC 0 0 9.81\n")
foreach(case "missing.log|missing.log: cannot open" "garbage.log|garbage.log: not a log format"
             "floor-7.log|floor-7.log: ground truth on floor 7 \\(bundle floor index\\), which bundle [^\n]* does not have")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 log)
    list(GET parts 1 expected)
    execute_process(COMMAND ${FLOOR_LOCALIZE} evaluate --bundle ${bundle} --json ${OUT_DIR}/bad.json ${OUT_DIR}/walk-3.log ${OUT_DIR}/${log}
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT code EQUAL 1 OR NOT err MATCHES "${expected}" OR EXISTS ${OUT_DIR}/bad.json)
        message(FATAL_ERROR "floor-localize evaluate with ${log}: exit ${code}, stderr:\n${err}")
    endif()
endforeach()

# A plot folder that cannot be made fails (an output error, 3) before any walk runs.
file(WRITE ${OUT_DIR}/a-file "")
execute_process(COMMAND ${FLOOR_LOCALIZE} evaluate --bundle ${bundle} --plots ${OUT_DIR}/a-file --json ${OUT_DIR}/bad.json ${OUT_DIR}/walk-3.log
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 3 OR NOT err MATCHES "cannot create the plot folder [^\n]*a-file" OR EXISTS ${OUT_DIR}/bad.json)
    message(FATAL_ERROR "floor-localize evaluate --plots onto a file: exit ${code}, stderr:\n${err}")
endif()
