// Linking matrices of real yarn loops (data/external/curves, with their certificates) and of generated links:
// exact counts, the direct closed-form sum and Barnes–Hut within its stated bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "hsig/io/bcc.hpp"
#include "hsig/kernel/certified_linking.hpp"
#include "hsig/kernel/detail/box_tree.hpp"
#include "hsig/kernel/errors.hpp"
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

TEST_P(YarnCertificates, CertifiedLinkingMatchesCertificate) {
  const std::string name = GetParam();
  if (!std::filesystem::exists(kCurves + name + ".bcc")) GTEST_SKIP() << "shared data not present";
  const CurveSet file = io::read_bcc(kCurves + name + ".bcc");
  const Eigen::MatrixXd cert = certificate(kCurves + name + ".linking.txt");
  const CertifiedLinking c = certified_linking(file, name);
  EXPECT_EQ(c.linking.matrix, cert) << name;
  EXPECT_GE(c.segments, c.spans);
  std::size_t edges = 0;
  for (const auto& l : c.loops) edges += l.simplex_count();
  EXPECT_EQ(edges, c.segments);
  // The proof itself, checked from outside: the polygons' vertices lie on the splines (the chords' ends are
  // de Casteljau points, parameters k / 2^d of their spans), so a fine uniform sampling links the same way.
  EXPECT_EQ(linking_matrix_exact(sample_curves(file, 16, name)).matrix, cert) << name;
}

INSTANTIATE_TEST_SUITE_P(SharedData, YarnCertificates, ::testing::Values("glove", "knittubeinit", "knittubebroken"));

// Barnes–Hut on the certified polygons against the certificates (the exact integers): the per-entry error estimate
// tracks the actual error — over the entries where either exceeds 1e-4, never below 0.4 of it, and within 10x for
// at least 85% of them — and with a tolerance every entry's estimate comes within it.
TEST_P(YarnCertificates, BarnesHutEstimatesTrackTheActualError) {
  const std::string name = GetParam();
  if (!std::filesystem::exists(kCurves + name + ".bcc")) GTEST_SKIP() << "shared data not present";
  const CurveSet file = io::read_bcc(kCurves + name + ".bcc");
  const Eigen::MatrixXd cert = certificate(kCurves + name + ".linking.txt");
  CertifyOptions co;
  co.count = false;
  co.threads = 0;
  const CertifiedLinking c = certified_linking(file, name, co);
  EXPECT_EQ(c.linking.matrix.size(), 0);  // not counted
  const LinkingResult bh = linking_matrix_barnes_hut(c.loops, 0.5, 0);
  int considered = 0, within = 0;
  double lowest = INFINITY, max_error = 0;
  for (Eigen::Index a = 0; a < cert.rows(); ++a)
    for (Eigen::Index b = a + 1; b < cert.cols(); ++b) {
      const double err = std::abs(bh.matrix(a, b) - cert(a, b)), est = bh.error_estimate(a, b);
      max_error = std::max(max_error, err);
      if (std::max(err, est) <= 1e-4) continue;
      ++considered;
      lowest = std::min(lowest, est / err);
      if (est <= 10 * err && err <= 10 * est) ++within;
    }
  EXPECT_GT(considered, 100) << name;  // the comparison is not between zeros
  EXPECT_GE(lowest, 0.4) << name;
  EXPECT_GE(within, 0.85 * considered) << name;
  EXPECT_LT(max_error, 0.05) << name;
  EXPECT_GE(bh.max_error_estimate, 0.5 * max_error) << name;
  EXPECT_GT(bh.far_pairs, 0u);
  EXPECT_EQ(bh.refined_pairs, 0u);
  const LinkingResult tight = linking_matrix_barnes_hut(c.loops, 0.5, 0, 2e-3);
  EXPECT_GT(tight.refined_pairs, 0u) << name;
  EXPECT_LE(tight.max_error_estimate, 2e-3) << name;
  // An estimate, not a bound: the actual error may exceed the tolerance, by as much as the estimate may fall
  // short (the 0.4 above).
  EXPECT_LE((tight.matrix - cert).cwiseAbs().maxCoeff(), 2e-3 / 0.4) << name;
}

namespace {

// A closed cubic Bézier curve from straight segments through the given corners (control points at thirds).
SplineCurve bezier_polygon(const std::vector<Eigen::Vector3d>& corners) {
  SplineCurve c;
  c.closed = true;
  c.control.resize(3, 3 * static_cast<long>(corners.size()));
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector3d a = corners[i], b = corners[(i + 1) % corners.size()];
    c.control.col(3 * i) = a;
    c.control.col(3 * i + 1) = (2 * a + b) / 3;
    c.control.col(3 * i + 2) = (a + 2 * b) / 3;
  }
  return c;
}

// The unit circle in the z = `z` plane as 4 cubic Bézier spans (the standard 0.5523 handles), centred at (cx, 0, z)
// in the plane spanned by axes (a, b).
SplineCurve bezier_circle(const Eigen::Vector3d& centre, int a, int b) {
  const double k = 0.5522847498;
  SplineCurve c;
  c.closed = true;
  c.control.resize(3, 12);
  const double px[12] = {1, 1, k, 0, -k, -1, -1, -1, -k, 0, k, 1};
  const double py[12] = {0, k, 1, 1, 1, k, 0, -k, -1, -1, -1, -k};
  for (int i = 0; i < 12; ++i) {
    Eigen::Vector3d p = centre;
    p[a] += px[i];
    p[b] += py[i];
    c.control.col(i) = p;
  }
  return c;
}

}  // namespace

TEST(CertifiedLinking, ResolvesWhatOneSamplePerSpanGetsWrong) {
  // A vertical loop through (0.6, 0.6): inside the unit circle (distance 0.85), outside the square of its four
  // span ends (|x| + |y| = 1.2 > 1).  The circle links it once; its chords do not.
  CurveSet set;
  set.kind = SplineKind::Bezier;
  set.curves.push_back(bezier_circle(Eigen::Vector3d::Zero(), 0, 1));
  set.curves.push_back(bezier_polygon({{0.6, 0.6, -2}, {0.6, 0.6, 2}, {5, 5, 2}, {5, 5, -2}}));
  const double coarse = linking_matrix_exact(sample_curves(set, 1, "test")).matrix(0, 1);
  EXPECT_EQ(coarse, 0) << "one sample per span misses the link";
  const CertifiedLinking c = certified_linking(set, "test");
  EXPECT_EQ(std::abs(c.linking.matrix(0, 1)), 1);
  EXPECT_EQ(c.linking.matrix(0, 1), linking_matrix_exact(sample_curves(set, 64, "test")).matrix(0, 1));
  EXPECT_GT(c.segments, c.spans);
  EXPECT_GE(c.rounds, 1);
  // Moved outside the circle (distance 1.13), it is not linked, and certification says so.
  set.curves[1] = bezier_polygon({{0.8, 0.8, -2}, {0.8, 0.8, 2}, {5, 5, 2}, {5, 5, -2}});
  EXPECT_EQ(certified_linking(set, "test").linking.matrix(0, 1), 0);
}

TEST(CertifiedLinking, CurvesThatMeetAreRefused) {
  // A circle in the xz-plane through (1, 0, 0), a point of the unit circle in the xy-plane.
  CurveSet set;
  set.kind = SplineKind::Bezier;
  set.curves.push_back(bezier_circle(Eigen::Vector3d::Zero(), 0, 1));
  set.curves.push_back(bezier_circle(Eigen::Vector3d(1, 0, 1), 0, 2));
  try {
    certified_linking(set, "touching.bcc");
    FAIL() << "touching curves were certified";
  } catch (const DegenerateGeometry& e) {
    EXPECT_NE(std::string(e.what()).find("touching.bcc"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("curves 0 and 1"), std::string::npos) << e.what();
  }
}

TEST(CertifiedLinking, EveryCurveKindAgreesWithFineSampling) {
  // Two linked loops written as Catmull-Rom, B-spline and polyline control polygons: the certified matrix equals
  // a fine sampling's, and the link is the Hopf link's +-1.
  const Chain hopf = hopf_link(12);
  for (const SplineKind kind : {SplineKind::CatmullRom, SplineKind::BSpline, SplineKind::Polyline}) {
    CurveSet set;
    set.kind = kind;
    for (const auto& comp : hopf.components) {
      SplineCurve c;
      c.closed = true;
      c.control = comp.vertices;
      set.curves.push_back(c);
    }
    const CertifiedLinking cert = certified_linking(set, "hopf");
    EXPECT_EQ(std::abs(cert.linking.matrix(0, 1)), 1) << static_cast<int>(kind);
    EXPECT_EQ(cert.linking.matrix, linking_matrix_exact(sample_curves(set, 32, "hopf")).matrix)
        << static_cast<int>(kind);
  }
}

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

TEST(Linking, SparseExactResultIsTheLinkedPairsOfTheMatrix) {
  // A chain of rings and Borromean rings beside it: the sparse count lists exactly the non-zero pairs of the dense
  // matrix, in increasing (a, b), with no matrix; the dense result carries the same list.
  std::vector<Component> loops = ring_chain(300, 24);
  const Chain b = borromean_rings(90);
  for (const auto& c : b.components)
    loops.push_back(transformed(c, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 30, 0)));
  const LinkingResult dense = linking_matrix_exact(loops, 2);
  const LinkingResult sparse = linking_matrix_exact(loops, 3, true);
  EXPECT_EQ(sparse.matrix.size(), 0);
  std::vector<LinkedPair> expected;
  for (Eigen::Index a = 0; a < dense.matrix.rows(); ++a)
    for (Eigen::Index c = a + 1; c < dense.matrix.cols(); ++c)
      if (dense.matrix(a, c) != 0)
        expected.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(c),
                            static_cast<std::int64_t>(dense.matrix(a, c))});
  ASSERT_EQ(expected.size(), 299u);  // neighbours in the chain; the Borromean rings link pairwise 0
  for (const auto* r : {&dense, &sparse}) {
    ASSERT_EQ(r->linked.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(r->linked[i].a, expected[i].a) << i;
      EXPECT_EQ(r->linked[i].b, expected[i].b) << i;
      EXPECT_EQ(r->linked[i].lk, expected[i].lk) << i;
      EXPECT_EQ(std::abs(r->linked[i].lk), 1) << i;
      EXPECT_EQ(r->linked[i].b, r->linked[i].a + 1) << i;
    }
  }
  EXPECT_EQ(sparse.candidates, dense.candidates);
  LinkingOptions bh;
  bh.method = LinkingMethod::BarnesHut;
  bh.sparse = true;
  EXPECT_THROW(linking_matrix(loops, bh), InputError);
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
    EXPECT_LE(err, 10 * bh.max_error_estimate + 1e-9) << theta;
    EXPECT_LT(err, 0.5) << theta;  // still rounds to the exact integers
    EXPECT_GT(bh.far_pairs, 0u);
  }
}

TEST(Linking, ResultsDoNotDependOnTheThreadCount) {
  // Generated links of several loops: every method gives bit-identical matrices on 1, 2, 3 and 8 threads.
  std::vector<Component> loops = ring_chain(40, 60);
  const Chain b = borromean_rings(90);
  for (const auto& c : b.components)
    loops.push_back(transformed(c, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 30, 0)));
  for (const LinkingMethod m : {LinkingMethod::Exact, LinkingMethod::Direct, LinkingMethod::BarnesHut}) {
    LinkingOptions o;
    o.method = m;
    o.threads = 1;
    const LinkingResult one = linking_matrix(loops, o);
    for (const int t : {2, 3, 8}) {
      o.threads = t;
      const LinkingResult r = linking_matrix(loops, o);
      EXPECT_TRUE(r.matrix == one.matrix) << to_string(m) << " on " << t << " threads";
      EXPECT_EQ(r.near_pairs, one.near_pairs) << to_string(m);
      EXPECT_EQ(r.far_pairs, one.far_pairs) << to_string(m);
      EXPECT_EQ(r.candidates, one.candidates) << to_string(m);
      EXPECT_TRUE(r.error_estimate == one.error_estimate) << to_string(m);
    }
  }
}

TEST(Linking, BoxTreeBuiltOnTwoThreadsAnswersAsTheSerialOne) {
  // Above 2^12 boxes the tree's two halves are built on two threads: every query must report the same boxes in
  // the same order as the serial tree's (what makes the matrices independent of the thread count).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(0, 100), size(0, 2);
  for (const std::size_t n : {std::size_t{4095}, std::size_t{4097}, std::size_t{40000}}) {
    std::vector<double> boxes(6 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        boxes[6 * i + 2 * d] = at(rng);
        boxes[6 * i + 2 * d + 1] = boxes[6 * i + 2 * d] + size(rng);
      }
    const detail::BoxTree serial(3, boxes, 1), parallel(3, boxes, 2);
    std::size_t reported = 0;
    for (std::size_t q = 0; q < 2000; ++q) {
      std::vector<std::size_t> a, b;
      serial.query_fast(&boxes[6 * (q * 7919 % n)], [&](std::size_t i) { a.push_back(i); });
      parallel.query_fast(&boxes[6 * (q * 7919 % n)], [&](std::size_t i) { b.push_back(i); });
      ASSERT_EQ(a, b) << n << " boxes, query " << q;
      reported += a.size();
    }
    EXPECT_GT(reported, 2000u) << n;  // every query finds at least its own box
  }
}

TEST_P(YarnCertificates, CertifiedLinkingDoesNotDependOnTheThreadCount) {
  const std::string name = GetParam();
  if (!std::filesystem::exists(kCurves + name + ".bcc")) GTEST_SKIP() << "shared data not present";
  const CurveSet file = io::read_bcc(kCurves + name + ".bcc");
  CertifyOptions o;
  o.threads = 1;
  const CertifiedLinking one = certified_linking(file, name, o);
  o.threads = 3;
  const CertifiedLinking three = certified_linking(file, name, o);
  EXPECT_EQ(one.segments, three.segments);
  EXPECT_EQ(one.rounds, three.rounds);
  EXPECT_TRUE(one.linking.matrix == three.linking.matrix);
  ASSERT_EQ(one.loops.size(), three.loops.size());
  for (std::size_t i = 0; i < one.loops.size(); ++i) EXPECT_TRUE(one.loops[i].vertices == three.loops[i].vertices) << i;
}
