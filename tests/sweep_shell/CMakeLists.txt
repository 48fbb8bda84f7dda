# The sweep's shell paths (bench/sweep/), beside tests/sweep's Catch2 cases
# but not labelled "unit": they run the release executable only.
#   sweep_parallel  GNU parallel: 1 shard against 4, a shard killed and
#                   resumed, OMPL's own statistics script on the logs
#   sweep_slurm     a single-node Slurm on localhost (an array of 4 tasks,
#                   slurm_submit.sh), skipped (exit 77) when its daemons
#                   cannot start here
#   sweep_isolate   `sweep run --isolate`: out of memory, faults and kills
#   sweep_chaos     random SIGTERM and SIGKILL to the driver, GNU parallel,
#                   shards and isolated runs over 24 rounds, then the
#                   documented resume: every run once
find_program(LTLMP_BASH bash REQUIRED)
# NAME runs SCRIPT LTLMP WORKDIR, with LABELS (a list) and the test
# properties that follow.
function(ltlmp_shell_test name script labels)
  add_test(NAME ${name}
           COMMAND ${LTLMP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:ltlmp>
                   ${CMAKE_CURRENT_BINARY_DIR}/${name}-work)
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" ${ARGN})
endfunction()
ltlmp_shell_test(sweep_parallel parallel_test.sh "sweep;parallel" TIMEOUT 300)
ltlmp_shell_test(sweep_slurm slurm_test.sh "sweep;slurm" TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
ltlmp_shell_test(sweep_isolate isolate_test.sh "sweep;isolate" TIMEOUT 300)
ltlmp_shell_test(sweep_chaos chaos_test.sh "sweep;parallel;chaos" TIMEOUT 240 RUN_SERIAL ON)
