ltlmp_add_test(test_product LABELS product
  SOURCES test_product.cpp test_admissible.cpp test_anchor.cpp test_scale.cpp test_lazy.cpp test_forbidden.cpp
          test_strategy_names.cpp
          test_capacity.cpp test_multi_arm.cpp test_makespan.cpp
  LIBS ltlmp::product)

# `ltlmp task-plan` end to end: exit codes, stdout, plan JSON (contracts §3, §5).
if(TARGET ltlmp)
  ltlmp_add_test(test_task_plan_cli LABELS product cli SOURCES test_task_plan_cli.cpp
                 LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(test_task_plan_cli PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
  add_dependencies(test_task_plan_cli ltlmp)
endif()
