cmake_minimum_required(VERSION 3.20)
project(hsig VERSION 0.2.0 DESCRIPTION "Homology-class invariants and topology-aware path search" LANGUAGES CXX)

# Top level, or pulled in by add_subdirectory / FetchContent: then nothing of ours leaks into the parent (no
# global options, no forced build type) and the tests and benchmarks are off unless asked for.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(HSIG_TOP_LEVEL ON)
else()
  set(HSIG_TOP_LEVEL OFF)
endif()

set(HSIG_ALL_LIBRARIES kernel io topology search tasks)
set(HSIG_LIBRARIES "${HSIG_ALL_LIBRARIES}" CACHE STRING
    "hsig libraries to build, lowest layer first (kernel io topology search tasks); each needs the ones below it")
option(HSIG_BUILD_TOOLS "Build the hsig command line (needs every library)" ON)
option(HSIG_BUILD_TESTS "Build the test suite" ${HSIG_TOP_LEVEL})
option(HSIG_BUILD_BENCH "Build the benchmarks" ${HSIG_TOP_LEVEL})
option(HSIG_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(HSIG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(HSIG_DATA_DIR "${PROJECT_SOURCE_DIR}/data" CACHE PATH "The data folder the tests and benchmarks read")

if(HSIG_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type")
endif()
if(HSIG_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(HsigTargets)  # hsig_library(): the common settings of every library target

# Each library with the ones it needs; a library can be configured alone with them (-DHSIG_LIBRARIES=kernel
# builds the kernel and requires only Eigen, CGAL, GMP and GSL; -DHSIG_LIBRARIES="kernel;search" adds Boost).
set(HSIG_NEEDS_io kernel)
set(HSIG_NEEDS_topology kernel)
set(HSIG_NEEDS_search kernel)
set(HSIG_NEEDS_tasks kernel io topology search)
foreach(lib IN LISTS HSIG_ALL_LIBRARIES)
  if(lib IN_LIST HSIG_LIBRARIES)
    foreach(dep IN LISTS HSIG_NEEDS_${lib})
      if(NOT dep IN_LIST HSIG_LIBRARIES)
        message(FATAL_ERROR "HSIG_LIBRARIES: '${lib}' needs '${dep}'")
      endif()
    endforeach()
    include(cmake/hsig-${lib}.cmake)
  endif()
endforeach()

if(HSIG_BUILD_TOOLS AND "tasks" IN_LIST HSIG_LIBRARIES)
  find_package(CLI11 REQUIRED)
  add_executable(hsig tools/cli/hsig.cpp tools/cli/signature_command.cpp tools/cli/generate_command.cpp
                      tools/cli/skeleton_command.cpp tools/cli/plan_command.cpp tools/cli/large_blocks.cpp)
  target_link_libraries(hsig PRIVATE hsig::tasks CLI11::CLI11 hsig_build_flags)
  target_compile_definitions(hsig PRIVATE HSIG_VERSION="${PROJECT_VERSION}")
  install(TARGETS hsig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The installable package: find_package(hsig REQUIRED COMPONENTS kernel search ...).
set(HSIG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hsig)
configure_package_config_file(cmake/hsigConfig.cmake.in ${PROJECT_BINARY_DIR}/hsigConfig.cmake
                              INSTALL_DESTINATION ${HSIG_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hsigConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hsigConfig.cmake ${PROJECT_BINARY_DIR}/hsigConfigVersion.cmake
        DESTINATION ${HSIG_CMAKE_DIR})

if(HSIG_BUILD_TESTS AND "tasks" IN_LIST HSIG_LIBRARIES)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HSIG_BUILD_BENCH AND "tasks" IN_LIST HSIG_LIBRARIES)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
if(HSIG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND HSIG_TOP_LEVEL)
  add_custom_target(docs-api COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/Doxyfile
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "API reference into build/docs-api")
endif()
