// Linking matrices of real yarn loops (shared/data/curves, with their certificates) and of generated links:
// exact counts, the direct closed-form sum and Barnes–Hut within its stated bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hsig/io/bcc.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/linking.hpp"

using namespace hsig;
using namespace hsig::kernel;

namespace {

const std::string kCurves = std::string(HSIG_SHARED_DATA) + "/curves/";

// Reads a .linking.txt certificate: loop count, then "i,j,lk" lines.
Eigen::MatrixXd certificate(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  in >> n;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    int i, j, lk;
    char c1, c2;
    if (ss >> i >> c1 >> j >> c2 >> lk) m(i, j) = m(j, i) = lk;
  }
  return m;
}

}  // namespace

class YarnCertificates : public ::testing::TestWithParam<std::string> {};

TEST_P(YarnCertificates, ExactLinkingMatchesCertificateAtConvergedSampling) {
  const std::string name = GetParam();
  if (!std::filesystem::exists(kCurves + name + ".bcc")) GTEST_SKIP() << "shared data not present";
  const CurveSet file = io::read_bcc(kCurves + name + ".bcc");
  const Eigen::MatrixXd cert = certificate(kCurves + name + ".linking.txt");
  ASSERT_EQ(static_cast<Eigen::Index>(file.curves.size()), cert.rows());
  const ConvergedLinking conv = linking_at_converged_sampling(file, name);
  EXPECT_EQ(conv.linking.matrix, cert) << name << " at " << conv.samples << " samples per span";
  EXPECT_EQ(conv.linking.matrix, conv.linking.matrix.transpose());
  // Doubling the accepted sampling once more still changes nothing.
  const auto finer = sample_curves(file, 2 * conv.samples, name);
  EXPECT_EQ(linking_matrix_exact(finer).matrix, cert);
}

INSTANTIATE_TEST_SUITE_P(SharedData, YarnCertificates, ::testing::Values("glove", "knittubeinit", "knittubebroken"));

TEST(Linking, ThousandsOfLoops) {
  // 2000 rings of 50 segments (10^5 segments): neighbours link, with the sign worked out in generators.hpp.
  const auto rings = ring_chain(2000, 50);
  const LinkingResult r = linking_matrix_exact(rings);
  for (int a = 0; a < 2000; ++a)
    for (int b = 0; b < 2000; ++b) {
      const double expected = (b == a + 1) ? (a % 2 ? 1 : -1) : (a == b + 1) ? (b % 2 ? 1 : -1) : 0;
      ASSERT_EQ(r.matrix(a, b), expected) << a << ", " << b;
    }
}

TEST(Linking, BarnesHutWithinItsBoundAndDirectAgrees) {
  // Generated links: Hopf (+-1), Borromean (0), torus knot and its core (-q).
  std::vector<Component> loops;
  const Chain hopf = hopf_link(80);
  loops.push_back(hopf.components[0]);
  loops.push_back(hopf.components[1]);
  for (auto& c : borromean_rings(120).components) {
    c = transformed(c, Eigen::Matrix3d::Identity(), Eigen::Vector3d(6, 0, 0));
    loops.push_back(c);
  }
  loops.push_back(transformed(torus_knot(2, 5, 800, 2.0, 0.7), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 8, 0)));
  loops.push_back(transformed(polygon_circle(3, 200, 2.0, Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity(),
                              Eigen::Vector3d(0, 8, 0)));
  const LinkingResult exact = linking_matrix_exact(loops);
  EXPECT_EQ(std::abs(exact.matrix(0, 1)), 1);
  EXPECT_EQ(exact.matrix(5, 6), -5);
  for (int i = 2; i < 5; ++i)
    for (int j = 2; j < 5; ++j) EXPECT_EQ(exact.matrix(i, j), 0);
  const LinkingResult direct = linking_matrix_direct(loops);
  EXPECT_LT((direct.matrix - exact.matrix).cwiseAbs().maxCoeff(), 1e-9);
  for (double theta : {0.3, 0.5}) {
    const LinkingResult bh = linking_matrix_barnes_hut(loops, theta);
    const double err = (bh.matrix - exact.matrix).cwiseAbs().maxCoeff();
    EXPECT_LE(err, bh.error_bound) << theta;
    EXPECT_LT(err, 0.5) << theta;  // still rounds to the exact integers
    EXPECT_GT(bh.far_pairs, 0u);
  }
}
