# hsig_library(NAME DIR <folder> SOURCES ...): one hsig library target, hsig_<NAME>, with its alias hsig::<NAME>,
# its public headers in <folder>/include (for the build and install trees), the project's warnings (not
# propagated), and install + export rules in its own export set, so that find_package(hsig COMPONENTS <NAME>)
# loads only what <NAME> needs.

# Warnings and sanitizers for hsig's own targets only; linked as $<BUILD_INTERFACE:...> so it is not exported.
add_library(hsig_build_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hsig_build_flags INTERFACE -Wall -Wextra -Wpedantic)
endif()
if(HSIG_BUILD_FUZZERS)
  # Coverage for libFuzzer everywhere; the sanitizers the fuzzers run under.
  target_compile_options(hsig_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                    -g -Wno-pass-failed)
  target_link_options(hsig_build_flags INTERFACE -fsanitize=address,undefined)
elseif(HSIG_SANITIZE)
  target_compile_options(hsig_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(hsig_build_flags INTERFACE -fsanitize=address,undefined)
endif()

function(hsig_library name)
  cmake_parse_arguments(ARG "" "DIR" "SOURCES" ${ARGN})
  add_library(hsig_${name} ${ARG_SOURCES})
  add_library(hsig::${name} ALIAS hsig_${name})
  set_target_properties(hsig_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_compile_features(hsig_${name} PUBLIC cxx_std_17)
  set(dir ${PROJECT_SOURCE_DIR}/${ARG_DIR})
  target_include_directories(hsig_${name} PUBLIC $<BUILD_INTERFACE:${dir}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(hsig_${name} PRIVATE $<BUILD_INTERFACE:hsig_build_flags>)
  install(TARGETS hsig_${name} EXPORT hsig-${name}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT hsig-${name}-targets NAMESPACE hsig:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hsig)
  install(DIRECTORY ${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
