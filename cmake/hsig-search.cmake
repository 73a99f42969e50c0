# search: the Space concept, H-augmented A*, the spaces (2-D, N-D and time grids, roadmaps, any BGL graph), edge
# labels and heuristics.  Needs the kernel and Boost.Graph's headers only: a search-only program links no image,
# YAML or mesh library.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
hsig_library(search DIR search SOURCES
  search/src/problem.cpp search/src/parallel.cpp search/src/integer_lattice.cpp search/src/edge_increments.cpp search/src/signature_table.cpp
  search/src/grid_space_2d.cpp search/src/grid_space_nd.cpp search/src/roadmap_space.cpp
  search/src/time_grid_space.cpp search/src/shadow_cells.cpp)
target_link_libraries(hsig_search PUBLIC hsig::kernel Boost::boost PRIVATE Threads::Threads)
