# kernel: chains, grids, roadmaps, curves and obstacle models as values; the signature evaluators (closed forms,
# quadrature, exact count), linking matrices, generators, the repair of mesh soups into solids.  Needs Eigen (public), CGAL + GMP and GSL (private).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(GSL REQUIRED)
find_package(Threads REQUIRED)
hsig_library(kernel DIR kernel SOURCES
  kernel/src/bit_vector.cpp kernel/src/chain.cpp kernel/src/grid.cpp kernel/src/curves.cpp kernel/src/mesh.cpp kernel/src/closed_forms.cpp
  kernel/src/quadrature.cpp kernel/src/exact.cpp kernel/src/partition_sum.cpp kernel/src/signature.cpp
  kernel/src/generators.cpp kernel/src/path_frame.cpp kernel/src/linking.cpp kernel/src/linking_barnes_hut.cpp kernel/src/box_tree.cpp kernel/src/certified_linking.cpp
  kernel/src/obstacle_model.cpp)
# The floating-point kernels (quadrature, closed forms) vectorize only with sqrt free of errno and of the rounding
# mode (CGAL's target adds -frounding-math to every file, under which GCC keeps each sqrt a scalar call) and selects
# free of FP-trap semantics; nothing there uses CGAL, reads errno or exception flags, or changes the rounding mode.
# The exact predicates (exact.cpp) keep the semantics that CGAL's interval arithmetic relies on.
set_source_files_properties(kernel/src/quadrature.cpp kernel/src/closed_forms.cpp kernel/src/linking_barnes_hut.cpp
  PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fno-rounding-math;-fopenmp-simd")
target_link_libraries(hsig_kernel PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL GSL::gsl Threads::Threads)
