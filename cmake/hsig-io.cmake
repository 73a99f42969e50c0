# io: readers and writers of chains, curves, maps, grids, roadmaps and meshes, into and out of the kernel's values.
# Needs nlohmann-json (public), libpng, yaml-cpp, Boost.Graph's readers, assimp, CGAL's mesh repair and OctoMap
# (private).
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
find_package(octomap REQUIRED)
hsig_library(io SOURCES
  io/src/file_kind.cpp io/src/input_file.cpp io/src/json_read.cpp io/src/chain_json.cpp io/src/chain_files.cpp
  io/src/bcc.cpp io/src/output_set.cpp io/src/map2d.cpp io/src/svg.cpp io/src/grid_json.cpp io/src/roadmap_graph.cpp
  io/src/polylines.cpp io/src/scenarios.cpp io/src/mesh_assimp.cpp io/src/mesh_repair.cpp io/src/linking_certificate.cpp io/src/child_process.cpp io/src/fd_io.cpp
  io/src/octomap.cpp)
target_link_libraries(hsig_io PUBLIC hsig::kernel nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG yaml-cpp Boost::graph assimp::assimp CGAL::CGAL octomap octomath)
