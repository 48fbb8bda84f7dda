# Runs the built `ltlmp` executable and checks exit codes, stderr and output.
if(TARGET ltlmp)
  ltlmp_add_test(test_cli LABELS cli SOURCES test_cli.cpp
                 LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
  add_dependencies(test_cli ltlmp)
  # ltlmp_add_test's LABELS do not reach the discovered tests yet (Catch2 v2's
  # catch_discover_tests splits a list-valued property); label the directory.
  set_property(DIRECTORY APPEND PROPERTY LABELS unit cli)
endif()
