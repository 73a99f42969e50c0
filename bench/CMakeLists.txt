add_executable(hsig_bench bench_kernel.cpp)
target_link_libraries(hsig_bench PRIVATE hsig_kernel hsig_io benchmark::benchmark)
target_compile_definitions(hsig_bench PRIVATE HSIG_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")

add_executable(hsig_search_bench bench_search.cpp)
target_link_libraries(hsig_search_bench PRIVATE hsig_search hsig_io benchmark::benchmark)
target_compile_definitions(hsig_search_bench PRIVATE HSIG_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  HSIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
