// Chain JSON and BCC readers: round trips and errors that name the file and the place.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "allocation_counter.hpp"
#include "hsig/io/bcc.hpp"
#include "hsig/io/chain_files.hpp"
#include "hsig/io/chain_json.hpp"
#include "hsig/kernel/generators.hpp"

using namespace hsig;
using namespace hsig::kernel;
namespace fs = std::filesystem;

namespace {

std::string expect_error(const std::string& text) {
  try {
    io::chain_from_json(nlohmann::json::parse(text), "case.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return {};
}

}  // namespace

TEST(ChainJson, RoundTrip) {
  Chain ch = hopf_link(16);
  ch.components[1].coefficients[3] = -2;
  const fs::path p = fs::temp_directory_path() / "hsig_roundtrip.json";
  io::write_chain_any(p.string(), ch);
  const Chain back = io::read_chain_json(p.string());
  ASSERT_EQ(back.components.size(), 2u);
  EXPECT_EQ(back.components[1].coefficients, ch.components[1].coefficients);
  EXPECT_EQ(back.components[0].indices, ch.components[0].indices);
  EXPECT_EQ(back.components[0].vertices, ch.components[0].vertices);
  fs::remove(p);
}

TEST(ChainJson, ErrorsNameThePlace) {
  EXPECT_NE(expect_error(R"({"components": []})").find("dimension"), std::string::npos);
  EXPECT_NE(expect_error(R"({"dimension": 2, "components": [{"vertices": [[0, 0, 1]], "simplices": [[0]]}]})")
                .find("components[0].vertices[0]"),
            std::string::npos);
  EXPECT_NE(expect_error(R"({"dimension": 2, "components": [{"vertices": [[0, 0]], "simplices": [[1]]}]})")
                .find("components[0].simplices[0]"),
            std::string::npos);
  EXPECT_NE(expect_error(R"({"dimension": 2, "components": [{"vertices": [[0, "x"]], "simplices": [[0]]}]})")
                .find("not a number"),
            std::string::npos);
  EXPECT_NE(
      expect_error(R"({"dimension": 2, "components": [{"vertices": [[0, 0], [1, 0]], "simplices": [[0], [0, 1]]}]})")
          .find("mixed simplex dimensions"),
      std::string::npos);
  EXPECT_NE(
      expect_error(
          R"({"dimension": 2, "components": [{"vertices": [[0, 0]], "simplices": [[0]], "coefficients": [1.5]}]})")
          .find("must be an integer"),
      std::string::npos);
}

TEST(Bcc, RejectsBadFiles) {
  const fs::path p = fs::temp_directory_path() / "hsig_bad.bcc";
  {
    std::ofstream out(p, std::ios::binary);
    out << "NOTBCC";
  }
  EXPECT_THROW(io::read_bcc(p.string()), InputError);
  {
    // A valid header announcing one closed curve of 3 points, but the file ends after one point.
    char header[64] = {'B', 'C', 'C', 0x44, 'C', '0', 3, 1};
    const std::uint64_t curves = 1, points = 3;
    std::memcpy(header + 8, &curves, 8);
    std::memcpy(header + 16, &points, 8);
    std::ofstream out(p, std::ios::binary);
    out.write(header, 64);
    const std::int32_t n = -3;
    out.write(reinterpret_cast<const char*>(&n), 4);
    const float xyz[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(xyz), 12);
  }
  try {
    io::read_bcc(p.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

TEST(Bcc, SampledLoopsAreClosedAndInterpolateCatmullRom) {
  // A closed Catmull–Rom curve passes through its control points: the samples at t = 0 are the control points.
  CurveSet f;
  f.kind = SplineKind::CatmullRom;
  SplineCurve c;
  c.closed = true;
  c.control.resize(3, 4);
  c.control << 1, 0, -1, 0, 0, 1, 0, -1, 0, 0, 0, 0;
  f.curves.push_back(c);
  const auto loops = sample_curves(f, 3, "mem");
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(is_closed(loops[0]));
  EXPECT_EQ(loops[0].simplex_count(), 12u);
  for (int i = 0; i < 4; ++i) EXPECT_LT((loops[0].vertices.col(3 * i) - c.control.col(i)).norm(), 1e-15);
}

// Reading an OBJ of many objects is linear in the file: doubling the objects (rings of 50 segments, one `o` and
// one `l` polyline each) at most doubles the bytes the reader allocates.  A union-find over every vertex of the
// file per object once made the work quadratic (2,000 rings allocated four times what 1,000 did).
TEST(ChainObj, ReadingManyObjectsAllocatesInProportionToTheFile) {
  if (!hsig::test::allocation_counting_available()) GTEST_SKIP() << "sanitizer builds keep their own operator new";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hsig_obj_linear";
  std::filesystem::create_directories(dir);
  auto write_rings = [&](int rings) {
    const std::string path = (dir / ("rings" + std::to_string(rings) + ".obj")).string();
    std::ofstream out(path);
    int first = 1;
    for (int k = 0; k < rings; ++k) {
      out << "o ring" << k << "\n";
      for (int i = 0; i < 50; ++i) {
        const double t = 2 * 3.14159265358979 * i / 50;
        out << "v " << 1.5 * k + std::cos(t) << " " << (k % 2 ? 0.0 : std::sin(t)) << " "
            << (k % 2 ? std::sin(t) : 0.0) << "\n";
      }
      out << "l";
      for (int i = 0; i < 50; ++i) out << " " << first + i;
      out << " " << first << "\n";
      first += 50;
    }
    return path;
  };
  auto bytes_to_read = [](const std::string& path, std::size_t* components) {
    const std::size_t before = hsig::test::allocated_bytes();
    const auto chain = hsig::io::read_chain_any(path);
    *components = chain.components.size();
    return static_cast<double>(hsig::test::allocated_bytes() - before);
  };
  std::size_t c1 = 0, c2 = 0;
  const double one = bytes_to_read(write_rings(1000), &c1);
  const double two = bytes_to_read(write_rings(2000), &c2);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(c1, 1000u);
  EXPECT_EQ(c2, 2000u);
  EXPECT_GT(one, 0);
  EXPECT_LE(two / one, 2.3) << one << " bytes for 1,000 rings, " << two << " for 2,000";
}


// Every chain format reads the same chain from the same model: 300 interlocked rings (a chain of loops, 40
// segments each) written as JSON, OBJ and PLY read back to the same components, vertices (exactly: every writer
// prints 17 digits) and segments, in the same order.
TEST(ChainFormats, EveryReaderGivesTheSameChainOfTheSameModel) {
  hsig::kernel::Chain model;
  model.dimension = 3;
  for (int k = 0; k < 300; ++k) {
    auto ring = hsig::kernel::make_component(3, 1, "ring" + std::to_string(k));
    for (int i = 0; i < 40; ++i) {
      const double t = 2 * 3.14159265358979 * i / 40;
      const Eigen::Vector3d p = k % 2 ? Eigen::Vector3d(1.5 * k + std::cos(t), 0, std::sin(t))
                                      : Eigen::Vector3d(1.5 * k + std::cos(t), std::sin(t), 0);
      ring.add_vertex(p);
    }
    for (int i = 0; i < 40; ++i) ring.add_simplex({i, (i + 1) % 40});
    model.components.push_back(ring);
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hsig_chain_formats";
  std::filesystem::create_directories(dir);
  for (const char* ext : {".json", ".obj", ".ply"}) {
    SCOPED_TRACE(ext);
    const std::string path = (dir / (std::string("rings") + ext)).string();
    hsig::io::write_chain_any(path, model);
    const hsig::kernel::Chain read = hsig::io::read_chain_any(path);
    ASSERT_EQ(read.dimension, 3);
    ASSERT_EQ(read.components.size(), model.components.size());
    for (std::size_t c = 0; c < model.components.size(); ++c) {
      const auto& a = model.components[c];
      const auto& b = read.components[c];
      ASSERT_EQ(b.vertices.cols(), a.vertices.cols()) << "component " << c;
      EXPECT_TRUE(b.vertices == a.vertices) << "component " << c;
      ASSERT_EQ(b.simplex_count(), a.simplex_count()) << "component " << c;
      for (std::size_t s = 0; s < a.simplex_count(); ++s)
        for (int i = 0; i < 2; ++i) ASSERT_EQ(b.simplex(s)[i], a.simplex(s)[i]) << "component " << c << " simplex " << s;
    }
  }
  std::filesystem::remove_all(dir);
}
