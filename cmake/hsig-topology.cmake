# topology: obstacles -> skeleta that generate their homology, and the checks that prove them.
hsig_library(topology SOURCES topology/src/representative_points.cpp)
target_link_libraries(hsig_topology PUBLIC hsig::kernel hsig::io)
