# Runs `mapcompiler generate` and then `mapcompiler survey` twice with the same options and
# seed and fails unless both runs wrote the same bytes (cmake -P).
# Variables: MAPCOMPILER, OUT_DIR.

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})

function(run_mapcompiler)
    execute_process(COMMAND ${MAPCOMPILER} ${ARGN} RESULT_VARIABLE code ERROR_VARIABLE errors)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "mapcompiler ${ARGN} exited with ${code}: ${errors}")
    endif()
endfunction()

function(require_same_bytes first second)
    file(SHA256 ${first} first_hash)
    file(SHA256 ${second} second_hash)
    if(NOT first_hash STREQUAL second_hash)
        message(FATAL_ERROR "${first} and ${second} differ although the options and seed are the same")
    endif()
endfunction()

foreach(run a b)
    run_mapcompiler(generate --floors 3 --size 60x40 --aps 12 --seed 42 -o ${OUT_DIR}/generated-${run}.floorplan.json)
    run_mapcompiler(survey ${OUT_DIR}/generated-${run}.floorplan.json --count 20 --seed 9
                    -o ${OUT_DIR}/surveyed-${run}.floorplan.json)
endforeach()
require_same_bytes(${OUT_DIR}/generated-a.floorplan.json ${OUT_DIR}/generated-b.floorplan.json)
require_same_bytes(${OUT_DIR}/surveyed-a.floorplan.json ${OUT_DIR}/surveyed-b.floorplan.json)

# A different seed must give a different building, or the seed is not used at all.
run_mapcompiler(generate --floors 3 --size 60x40 --aps 12 --seed 43 -o ${OUT_DIR}/generated-c.floorplan.json)
file(SHA256 ${OUT_DIR}/generated-a.floorplan.json seed42)
file(SHA256 ${OUT_DIR}/generated-c.floorplan.json seed43)
if(seed42 STREQUAL seed43)
    message(FATAL_ERROR "generate ignores --seed: seeds 42 and 43 gave the same file")
endif()
