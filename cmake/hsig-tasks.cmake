# tasks: one request/result call per command-line task (plan, signature, skeleton, generate), the results' JSON in
# one place, and the outputs written together.
find_package(nlohmann_json 3 REQUIRED)
hsig_library(tasks SOURCES tools/src/demo.cpp tools/src/plan.cpp tools/src/signature.cpp tools/src/generate.cpp tools/src/skeleton.cpp
  tools/src/options.cpp tools/src/verify.cpp)
target_link_libraries(hsig_tasks PUBLIC hsig::kernel hsig::io hsig::topology hsig::search
  nlohmann_json::nlohmann_json)
