# hsig examples: small programs to start from, built against the installed package.
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<hsig install prefix> && cmake --build build-examples
#   ctest --test-dir build-examples   (each example checks its own answer and exits non-zero if it is wrong)
cmake_minimum_required(VERSION 3.20)
project(hsig_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HSIG_EXAMPLES_KERNEL_ONLY "Build only the examples that need the kernel alone" OFF)
enable_testing()

# The kernel alone: no image, YAML, graph or mesh library is needed for linking numbers.
find_package(hsig 0.2 REQUIRED COMPONENTS kernel)
add_executable(linking_number linking_number.cpp)
target_link_libraries(linking_number PRIVATE hsig::kernel)
add_executable(paper_5d paper_5d.cpp)
target_link_libraries(paper_5d PRIVATE hsig::kernel)
add_test(NAME linking_number COMMAND linking_number)
add_test(NAME paper_5d COMMAND paper_5d)
if(HSIG_EXAMPLES_KERNEL_ONLY)
  return()
endif()

# The search on its own graphs needs the kernel and the search library only.
find_package(hsig 0.2 REQUIRED COMPONENTS search)
add_executable(grid_3d grid_3d.cpp)
target_link_libraries(grid_3d PRIVATE hsig::search)
add_executable(custom_space custom_space.cpp)
target_link_libraries(custom_space PRIVATE hsig::search)
add_executable(collapse_2d collapse_2d.cpp)
target_link_libraries(collapse_2d PRIVATE hsig::search)

# Maps from files and the whole plan task.
find_package(hsig 0.2 REQUIRED COMPONENTS io topology tasks)
add_executable(plan_2d plan_2d.cpp)
target_link_libraries(plan_2d PRIVATE hsig::search hsig::io hsig::topology)
add_executable(plan_task plan_task.cpp)
target_link_libraries(plan_task PRIVATE hsig::tasks)
add_executable(torus_genus torus_genus.cpp)
target_link_libraries(torus_genus PRIVATE hsig::io)

foreach(example grid_3d custom_space collapse_2d plan_2d plan_task torus_genus)
  add_test(NAME ${example} COMMAND ${example})
endforeach()
