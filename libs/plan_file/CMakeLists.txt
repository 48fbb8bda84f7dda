# The plan file (contracts §5, docs/plan-format.md): its types, writer and
# reader, and nothing of the planner that makes it, so that the viewer, the
# sweep and programs that only read plans link this alone. Its header keeps
# its place, <ltlmp/planner/plan_file.hpp>, and its namespace, planner::.
ltlmp_add_library(plan_file
  SOURCES src/plan_file.cpp
  PRIVATE_DEPS nlohmann_json::nlohmann_json $<BUILD_INTERFACE:ltlmp_detail>)
