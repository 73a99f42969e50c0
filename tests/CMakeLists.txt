find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(hsig_tests
  test_chain.cpp
  test_rules.cpp
  test_closed_forms.cpp
  test_acceptance.cpp
  test_paper.cpp
  test_exact.cpp
  test_linking.cpp
  test_io.cpp
  test_cli.cpp
  test_json_schema.cpp
  test_search_api.cpp
  test_fuzz_regressions.cpp
  test_robustness.cpp
  test_topology.cpp
  test_mesh.cpp
  test_search.cpp
  test_search_nd.cpp
  test_quotient.cpp
  test_skeleton_cli.cpp
  test_real_maps.cpp
  test_formats.cpp
  test_shadow_cells.cpp
  test_grids.cpp
  test_verified_classes.cpp
  test_hostile_inputs.cpp
  allocation_counter.cpp)
find_package(assimp REQUIRED)
target_link_libraries(hsig_tests PRIVATE hsig::tasks GTest::gtest_main assimp::assimp Boost::graph hsig_build_flags)
target_compile_definitions(hsig_tests PRIVATE
  HSIG_BINARY="$<TARGET_FILE:hsig>"
  HSIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HSIG_SHARED_DATA="${HSIG_DATA_DIR}/external")
add_dependencies(hsig_tests hsig make_octomap_example)

# Writes data/formats/rings.bt with OctoMap's API (the test Formats.OctoMapExampleIsReproducible compares).
find_package(octomap REQUIRED)
add_executable(make_octomap_example tools/make_octomap_example.cpp)
target_link_libraries(make_octomap_example PRIVATE octomap octomath)
target_compile_definitions(hsig_tests PRIVATE HSIG_MAKE_OCTOMAP="$<TARGET_FILE:make_octomap_example>")
# The hsig program's large-block operator new, in a test program of its own (it replaces operator new wherever it
# is linked).
add_executable(hsig_large_blocks_tests test_large_blocks.cpp ${PROJECT_SOURCE_DIR}/tools/cli/large_blocks.cpp)
target_link_libraries(hsig_large_blocks_tests PRIVATE GTest::gtest_main Threads::Threads hsig_build_flags)
gtest_discover_tests(hsig_large_blocks_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# A Graphviz module of "another build" (a wrong ABI number), for the module-loading test in test_formats.cpp.
add_library(fake_format_module MODULE tools/fake_format_module.cpp)
set_target_properties(fake_format_module PROPERTIES OUTPUT_NAME hsig_io_graph PREFIX "lib" SUFFIX ".so"
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fake-modules)
add_dependencies(hsig_tests fake_format_module)
target_compile_definitions(hsig_tests PRIVATE HSIG_FAKE_MODULE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fake-modules"
                                              HSIG_MODULE_BUILD_DIR="${HSIG_MODULE_BUILD_DIR}")
gtest_discover_tests(hsig_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The Space concept's compile-time check: a Space without table() must fail to compile with a message that says
# what is missing (the test passes when the compiler's output contains it).
add_test(NAME SpaceConcept.ReadableCompileError
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/search/include
          -I${PROJECT_SOURCE_DIR}/kernel/include ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/space_without_table.cpp)
set_tests_properties(SpaceConcept.ReadableCompileError PROPERTIES
  PASS_REGULAR_EXPRESSION "a Space needs `SignatureTable& table\\(\\) const`")

# The include graph runs down the layers.
add_test(NAME Layers.IncludeGraph COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-includes.sh ${PROJECT_SOURCE_DIR})

# The API reference builds without Doxygen warnings (every public declaration documented).
find_program(HSIG_DOXYGEN doxygen)
if(HSIG_DOXYGEN)
  add_test(NAME Docs.ApiReferenceWithoutWarnings COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-docs.sh ${PROJECT_SOURCE_DIR})
endif()
