# Runs the built `ltlmp` executable and checks exit codes, stderr and output.
if(TARGET ltlmp)
  ltlmp_add_test(test_cli LABELS cli SOURCES test_cli.cpp test_interrupt.cpp test_reach_cli.cpp
                 LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
  add_dependencies(test_cli ltlmp)
endif()
