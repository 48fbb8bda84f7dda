# cmake -DBUILD_DIR=... -DEXAMPLES_SRC=... -DDATA_DIR=... -DWORK_DIR=... -P run_examples.cmake
#
# Installs the build into a scratch prefix, builds docs/examples against it
# with find_package(ltlmp), and runs every example, checking what it prints.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
function(expect what pattern)
  if(NOT last_output MATCHES "${pattern}")
    message(FATAL_ERROR "${what} printed '${last_output}', expected '${pattern}'")
  endif()
  message(STATUS "${what}: ${last_output}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${EXAMPLES_SRC} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
set(bin ${WORK_DIR}/build)
set(baxter ${DATA_DIR}/scenarios/baxter.yaml)
run(${bin}/automaton_alone)
expect(automaton_alone "3 states; {a} {b} accepted")
run(${bin}/beam_search ${baxter} phi4 16)
expect(beam_search "beam search \\(width 16\\): cost [0-9]+, [0-9]+ steps \\(A\\*: 15\\)")
run(${bin}/custom_heuristic ${baxter} can trash)
expect(custom_heuristic "A\\* with hops-to-label cost 3, [0-9]+ expanded; Dijkstra cost 3, ")
# Straight lines are enough for PR2-1 (not for Baxter's phi4: the loop
# finds no guide whose every segment is a straight line).
run(${bin}/straight_line_backend ${DATA_DIR}/scenarios/pr2_1.yaml phi2)
expect(straight_line_backend "phi2 with straight-line: solved .*validate: valid")
