# tasks: one request/result call per command-line task (plan, signature, skeleton, generate), the results' JSON in
# one place, and the outputs written together.
find_package(nlohmann_json 3 REQUIRED)
hsig_library(tasks DIR tools/tasks SOURCES tools/tasks/src/demo.cpp tools/tasks/src/signature.cpp tools/tasks/src/generate.cpp tools/tasks/src/skeleton.cpp
  tools/tasks/src/options.cpp tools/tasks/src/verify.cpp
  tools/tasks/src/plan/plan.cpp tools/tasks/src/plan/support.cpp tools/tasks/src/plan/map2d.cpp
  tools/tasks/src/plan/scenarios.cpp tools/tasks/src/plan/grids.cpp tools/tasks/src/plan/roadmap.cpp
  tools/tasks/src/plan/world.cpp tools/tasks/src/plan/json.cpp tools/tasks/src/plan/pictures.cpp)
target_link_libraries(hsig_tasks PUBLIC hsig::kernel hsig::io hsig::topology hsig::search
  nlohmann_json::nlohmann_json)
