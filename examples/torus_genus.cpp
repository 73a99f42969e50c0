// A mesh file read with the io library: a torus written here as OBJ, read back through assimp (io's mesh module,
// loaded on this first mesh read), repaired and split into solids; the program checks that rank H_1 is 1.
// Usage: torus_genus [MESH-FILE]; without an argument, the torus drawn here.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <hsig/io/mesh.hpp>
#include <string>

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : "torus_genus_example.obj";
  if (argc == 1) {
    const int nu = 24, nv = 12;  // around the z axis, around the tube
    const double pi = std::acos(-1.0), R = 2, r = 0.5;
    std::ofstream out(path);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
        out << "v " << (R + r * std::cos(v)) * std::cos(u) << " " << (R + r * std::cos(v)) * std::sin(u) << " "
            << r * std::sin(v) << "\n";
      }
    auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv) + 1; };  // OBJ counts from 1
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j)
        out << "f " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << "\nf " << id(i, j) << " "
            << id(i + 1, j + 1) << " " << id(i, j + 1) << "\n";
  }
  try {
    const hsig::kernel::ObstacleModel model = hsig::io::read_obstacle_model({path});
    int rank = 0;
    for (const auto& solid : model.solids) rank += solid.h1_rank();
    std::printf("%s: %zu solid(s), %zu triangles, rank H_1 = %d\n", path.c_str(), model.solids.size(),
                model.defects.faces_read, rank);
    return argc > 1 || rank == 1 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "torus_genus: %s\n", e.what());
    return 2;
  }
}
