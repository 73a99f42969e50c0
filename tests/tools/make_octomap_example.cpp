// Writes data/formats/rings.bt with OctoMap's own API: a 3.2 x 3.2 x 1.6 m room at 0.1 m — a horizontal ring
// (R = 0.6 m, tube radius 0.15 m) about (1.0, 1.6, 0.8), a 0.3 m square pillar from floor to ceiling at (2.3, 1.6),
// every other voxel of the room known free except an unseen 0.4 x 0.4 x 0.4 m block in a corner (unknown).  The test
// Formats.OctoMapExampleIsReproducible runs it and compares the bytes with the committed file.
// Usage: make_octomap_example OUT.bt|OUT.ot (.ot: the full format, by AbstractOcTree::write)
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_octomap_example OUT.bt|OUT.ot\n");
    return 2;
  }
  const double res = 0.1;
  octomap::OcTree tree(res);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const double x = (i + 0.5) * res, y = (j + 0.5) * res, z = (k + 0.5) * res;
        if (i < 4 && j < 4 && k >= 12) continue;  // the unseen block: no measurement, unknown
        const double a = std::hypot(x - 1.0, y - 1.6) - 0.6;
        const bool ring = a * a + (z - 0.8) * (z - 0.8) <= 0.15 * 0.15;
        const bool pillar = std::abs(x - 2.3) <= 0.15 && std::abs(y - 1.6) <= 0.15;
        tree.updateNode(octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
                        ring || pillar);
      }
  tree.updateInnerOccupancy();
  tree.prune();
  const std::string out = argv[1];
  const bool full = out.size() > 3 && out.compare(out.size() - 3, 3, ".ot") == 0;
  return (full ? tree.write(out) : tree.writeBinary(out)) ? 0 : 1;
}
