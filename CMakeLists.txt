cmake_minimum_required(VERSION 3.20)
project(hsig VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HSIG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HSIG_BUILD_TESTS "Build the test suite" ON)
option(HSIG_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HSIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)

# kernel: the signature evaluator phi_S(w); depends on nothing of ours.
add_library(hsig_kernel
  kernel/src/chain.cpp
  kernel/src/closed_forms.cpp
  kernel/src/quadrature.cpp
  kernel/src/exact.cpp
  kernel/src/partition_sum.cpp
  kernel/src/signature.cpp
  kernel/src/generators.cpp
  kernel/src/linking.cpp
  kernel/src/box_tree.cpp)
target_include_directories(hsig_kernel PUBLIC kernel/include)
# The floating-point kernels (quadrature, closed forms) vectorize only with sqrt free of errno and selects free of
# FP-trap semantics; nothing there reads errno or exception flags.  The exact predicates (exact.cpp) keep the
# default floating-point semantics that CGAL's interval arithmetic relies on.
set_source_files_properties(kernel/src/quadrature.cpp kernel/src/closed_forms.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fopenmp-simd")
target_link_libraries(hsig_kernel PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL GSL::gsl Threads::Threads)

# io: chain JSON, BCC curves, 2-D maps (MovingAI, PGM, PNG, ROS YAML), SVG, atomic output files.
add_library(hsig_io io/src/chain_json.cpp io/src/bcc.cpp io/src/atomic_file.cpp io/src/grid_map.cpp io/src/svg.cpp
  io/src/grid_nd.cpp)
target_include_directories(hsig_io PUBLIC io/include)
target_link_libraries(hsig_io PUBLIC hsig_kernel hsig_topology hsig_search nlohmann_json::nlohmann_json PRIVATE PNG::PNG yaml-cpp)

# topology: obstacles -> skeleta (representative points of 2-D obstacles so far).
add_library(hsig_topology topology/src/representative_points.cpp)
target_include_directories(hsig_topology PUBLIC topology/include)
target_link_libraries(hsig_topology PUBLIC hsig_kernel)

# search: H-augmented graph search (lifted A*, 2-D grid space, edge signatures).
add_library(hsig_search search/src/edge_signatures.cpp search/src/edge_increments.cpp search/src/signature_table.cpp search/src/grid_space_2d.cpp
  search/src/grid_space_nd.cpp
  search/src/roadmap.cpp
  search/src/time_grid.cpp)
target_include_directories(hsig_search PUBLIC search/include)
target_link_libraries(hsig_search PUBLIC hsig_kernel hsig_topology Boost::graph)

add_executable(hsig tools/hsig.cpp)
target_link_libraries(hsig PRIVATE hsig_kernel hsig_io hsig_topology hsig_search CLI11::CLI11)

if(HSIG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HSIG_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
