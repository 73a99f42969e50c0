add_executable(hsig_bench bench_kernel.cpp)
target_link_libraries(hsig_bench PRIVATE hsig::kernel hsig::io benchmark::benchmark hsig_build_flags)
target_compile_definitions(hsig_bench PRIVATE HSIG_SHARED_DATA="${HSIG_DATA_DIR}/external")

add_executable(hsig_search_bench bench_search.cpp)
target_link_libraries(hsig_search_bench PRIVATE hsig::search hsig::io hsig::topology benchmark::benchmark
  hsig_build_flags)
target_compile_definitions(hsig_search_bench PRIVATE HSIG_SHARED_DATA="${HSIG_DATA_DIR}/external"
  HSIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hsig_skeleton_bench bench_skeleton.cpp)
target_link_libraries(hsig_skeleton_bench PRIVATE hsig::topology hsig::io benchmark::benchmark hsig_build_flags)
target_compile_definitions(hsig_skeleton_bench PRIVATE HSIG_SHARED_DATA="${HSIG_DATA_DIR}/external")

add_executable(hsig_grid_bench bench_grid3d.cpp)
target_link_libraries(hsig_grid_bench PRIVATE hsig::topology hsig::search benchmark::benchmark hsig_build_flags)
