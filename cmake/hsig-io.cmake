# io: readers and writers of chains, curves, maps, grids, roadmaps and meshes, into and out of the kernel's values.
# Needs nlohmann-json (public), libpng, expat (GraphML) and yaml-cpp (private); the mesh repair is the kernel's.  The readers that need a large
# library are loadable modules, opened on the first file of their kind (io/src/format_modules.hpp): assimp
# (meshes), OctoMap and Boost.Graph's Graphviz parser are linked by the modules only, not by programs that link io.
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(EXPAT REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(assimp REQUIRED)
find_package(octomap REQUIRED)
hsig_library(io DIR io SOURCES
  io/src/file_kind.cpp io/src/input_file.cpp io/src/json_read.cpp io/src/chain_json.cpp io/src/chain_files.cpp
  io/src/bcc.cpp io/src/output_set.cpp io/src/map2d.cpp io/src/svg.cpp io/src/grid_json.cpp io/src/roadmap_graph.cpp io/src/graphml_reader.cpp
  io/src/polylines.cpp io/src/scenarios.cpp io/src/mesh_assimp.cpp io/src/linking_certificate.cpp io/src/child_process.cpp io/src/fd_io.cpp
  io/src/octomap.cpp io/src/format_modules.cpp)
target_link_libraries(hsig_io PUBLIC hsig::kernel nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG EXPAT::EXPAT yaml-cpp ${CMAKE_DL_LIBS})

# The format modules: lib<name>.so in <build>/hsig-modules and <libdir>/hsig; symbols hidden but the entry point.
set(HSIG_MODULE_BUILD_DIR ${PROJECT_BINARY_DIR}/hsig-modules)
function(hsig_io_module name source)
  add_library(${name} MODULE ${source} io/src/fd_io.cpp)
  set_target_properties(${name} PROPERTIES PREFIX "lib" SUFFIX ".so" LIBRARY_OUTPUT_DIRECTORY ${HSIG_MODULE_BUILD_DIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/io/include ${PROJECT_SOURCE_DIR}/kernel/include)
  target_link_libraries(${name} PRIVATE hsig_build_flags ${ARGN})
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
  add_dependencies(hsig_io ${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hsig)
endfunction()
hsig_io_module(hsig_io_assimp io/src/modules/assimp_module.cpp assimp::assimp)
hsig_io_module(hsig_io_octomap io/src/modules/octomap_module.cpp hsig::kernel octomap octomath)
hsig_io_module(hsig_io_graph io/src/modules/graph_module.cpp Boost::graph)
set_source_files_properties(io/src/format_modules.cpp PROPERTIES COMPILE_DEFINITIONS
  "HSIG_BUILD_MODULE_DIR=\"${HSIG_MODULE_BUILD_DIR}\";HSIG_INSTALL_MODULE_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/hsig\";HSIG_INSTALL_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\"")
