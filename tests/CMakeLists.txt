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
  test_search.cpp
  test_search_nd.cpp)
target_link_libraries(hsig_tests PRIVATE hsig::tasks GTest::gtest_main hsig_build_flags)
target_compile_definitions(hsig_tests PRIVATE
  HSIG_BINARY="$<TARGET_FILE:hsig>"
  HSIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HSIG_SHARED_DATA="${HSIG_DATA_DIR}/external")
add_dependencies(hsig_tests hsig)
gtest_discover_tests(hsig_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
