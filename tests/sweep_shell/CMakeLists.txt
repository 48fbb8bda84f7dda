# The sweep's shell paths (bench/sweep/), beside tests/sweep's Catch2 cases
# but not labelled "unit": they run the release executable only.
# The shell paths, for real: GNU parallel (1 shard against 4, a shard killed
# and resumed, OMPL's own statistics script on the logs) and a single-node
# Slurm on localhost (an array of 4 tasks), skipped (exit 77) when its
# daemons cannot start here.
find_program(LTLMP_BASH bash REQUIRED)
add_test(NAME sweep_parallel
         COMMAND ${LTLMP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/parallel_test.sh $<TARGET_FILE:ltlmp>
                 ${CMAKE_CURRENT_BINARY_DIR}/parallel-work)
set_tests_properties(sweep_parallel PROPERTIES LABELS "sweep;parallel" TIMEOUT 300)
add_test(NAME sweep_slurm
         COMMAND ${LTLMP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:ltlmp>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm-work)
set_tests_properties(sweep_slurm PROPERTIES LABELS "sweep;slurm" TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
add_test(NAME sweep_isolate
         COMMAND ${LTLMP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/isolate_test.sh $<TARGET_FILE:ltlmp>
                 ${CMAKE_CURRENT_BINARY_DIR}/isolate-work)
set_tests_properties(sweep_isolate PROPERTIES LABELS "sweep;isolate" TIMEOUT 300)
# Random SIGTERM and SIGKILL to the driver, GNU parallel, shards and isolated
# runs over 24 rounds, then the documented resume: every run once.
add_test(NAME sweep_chaos
         COMMAND ${LTLMP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/chaos_test.sh $<TARGET_FILE:ltlmp>
                 ${CMAKE_CURRENT_BINARY_DIR}/chaos-work)
set_tests_properties(sweep_chaos PROPERTIES LABELS "sweep;parallel;chaos" TIMEOUT 240 RUN_SERIAL ON)
