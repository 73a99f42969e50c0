# topology: obstacles -> skeleta that generate their homology (points of 2-D obstacles, cubical generators of
# voxel obstacles in any dimension, loops of mesh solids by mean-curvature flow or voxels), and the checks that
# prove them.  Needs PHAT (boundary-matrix reduction) and GUDHI (the independent Betti numbers), both header-only
# Debian packages, CGAL (MCF skeleton, AABB trees) with Eigen, and Boost.
find_path(HSIG_PHAT_INCLUDE phat/compute_persistence_pairs.h REQUIRED)
find_path(HSIG_GUDHI_INCLUDE gudhi/Bitmap_cubical_complex.h REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CGAL REQUIRED)
hsig_library(topology DIR topology SOURCES topology/src/representative_points.cpp topology/src/cubical_homology.cpp
  topology/src/betti_gudhi.cpp topology/src/skeleton_checks.cpp topology/src/grid_skeleton.cpp
  topology/src/mesh_skeleton.cpp topology/src/mesh_skeleton_mcf.cpp topology/src/mesh_voxels.cpp)
target_include_directories(hsig_topology SYSTEM PRIVATE ${HSIG_PHAT_INCLUDE} ${HSIG_GUDHI_INCLUDE})
# MCF solves its sparse systems with Eigen.
set_source_files_properties(topology/src/mesh_skeleton_mcf.cpp PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)
target_link_libraries(hsig_topology PUBLIC hsig::kernel PRIVATE Boost::boost CGAL::CGAL)
