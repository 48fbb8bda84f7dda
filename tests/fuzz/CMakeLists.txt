# The fuzz targets (fuzz/targets) replayed on the committed corpus and on the
# findings kept as regressions (tests/fuzz/regressions/NAME), with the
# ordinary compiler and libraries: in the asan preset this is the check that
# no committed input makes a reader crash, leak or misbehave under ASan and
# UBSan (docs/reliability.md). libFuzzer itself is not needed.
if(NOT TARGET ltlmp::sweep)
  return()   # LTLMP_ONLY builds without the planner and sweeps
endif()
set(fuzz_targets formula hoa scenario geometry urdf srdf mesh cloud plan sweep)
# The replay driver compiled once for all ten.
add_library(ltlmp_fuzz_replay_main OBJECT replay_main.cpp)
target_link_libraries(ltlmp_fuzz_replay_main PRIVATE ltlmp_warnings ltlmp_sanitizers)
foreach(t IN LISTS fuzz_targets)
  add_executable(replay_${t} $<TARGET_OBJECTS:ltlmp_fuzz_replay_main> ${PROJECT_SOURCE_DIR}/fuzz/targets/${t}.cpp)
  target_compile_definitions(replay_${t} PRIVATE LTLMP_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(replay_${t} PRIVATE ltlmp_warnings ltlmp_sanitizers ltlmp::planner ltlmp::sweep)
  set(inputs ${PROJECT_SOURCE_DIR}/fuzz/corpus/${t})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  endif()
  add_test(NAME fuzz_replay_${t} COMMAND replay_${t} ${inputs})
  set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS "unit;fuzz"
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/fuzz/lsan.supp")
endforeach()

# The findings through the CLI: exit 2 and the message (findings_test.cpp).
if(TARGET ltlmp)
  ltlmp_add_test(test_fuzz_findings LABELS fuzz SOURCES findings_test.cpp LIBS ltlmp::automaton)
  target_compile_definitions(test_fuzz_findings PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
  add_dependencies(test_fuzz_findings ltlmp)
endif()
