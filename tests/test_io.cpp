// Chain JSON and BCC readers: round trips and errors that name the file and the place.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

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
