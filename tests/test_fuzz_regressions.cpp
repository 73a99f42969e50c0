// Replays every input in data/fuzz/<reader>/ — the seed corpora and every input a fuzzer once crashed, hung or
// exhausted memory on — through the reader it was found for (fuzz/reader_targets.hpp): each must be read or
// refused with an InputError, in the normal and in the sanitizer build (a hang fails by CTest's timeout).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../fuzz/reader_targets.hpp"
#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kFuzzData = fs::path(HSIG_SOURCE_DIR) / "data" / "fuzz";

using hsig::test::slurp;

class FuzzRegressions : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegressions, EveryInputIsReadOrRefused) {
  const std::string name = GetParam();
  const fs::path dir = kFuzzData / name;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  const fs::path work = fs::temp_directory_path() / ("hsig_fuzz_replay_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  std::size_t inputs = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    ++inputs;
    const std::string text = slurp(entry.path());
    if (name == "options") {
      hsig::fuzz::parse_options(text);
    } else {
      const auto& t = hsig::fuzz::reader_targets().at(name);
      for (const auto& [fixture, content] : t.fixtures)
        ASSERT_TRUE(hsig::fuzz::write_file((work / fixture).string(), content));
      const std::string path = (work / ("input" + t.extension)).string();
      ASSERT_TRUE(hsig::fuzz::write_file(path, text));
      EXPECT_NO_THROW(hsig::fuzz::run_target(t, path)) << entry.path();
    }
  }
  EXPECT_GT(inputs, 0u) << "no inputs in " << dir;
  fs::remove_all(work);
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzRegressions,
                         ::testing::Values("chain_json", "obj", "ply", "bcc", "certificate", "pgm", "png", "ros_yaml",
                                           "movingai", "scen", "octomap", "octomap_ot", "grid_json", "time_json",
                                           "graphml", "graphviz", "mesh_off", "mesh_stl", "mesh_ply", "mesh_soup",
                                           "options"));

}  // namespace
