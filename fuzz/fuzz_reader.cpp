// A libFuzzer target for one reader (HSIG_FUZZ_TARGET, a name of fuzz/reader_targets.hpp, or "options"): each input
// is written to a file with the reader's extension (its fixtures beside it) and read; refusals are fine, anything
// else is a finding.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "reader_targets.hpp"

namespace {

const hsig::fuzz::ReaderTarget* target() {
  static const hsig::fuzz::ReaderTarget* t = [] {
    const auto& all = hsig::fuzz::reader_targets();
    const auto it = all.find(HSIG_FUZZ_TARGET);
    return it == all.end() ? nullptr : &it->second;
  }();
  return t;
}

// A folder of this process's own for the input and its fixtures (in memory when /dev/shm is there).
std::string input_path() {
  const char* dir = std::getenv("HSIG_FUZZ_TMP");
  const std::string base = dir ? dir : (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
  const std::string folder = base + "/hsig-fuzz-" + std::to_string(::getpid());
  ::mkdir(folder.c_str(), 0700);
  for (const auto& [name, content] : target()->fixtures)
    if (!hsig::fuzz::write_file(folder + "/" + name, content)) std::abort();
  return folder + "/input" + target()->extension;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!target()) {
    hsig::fuzz::parse_options(text);
    return 0;
  }
  static const std::string path = input_path();
  if (!hsig::fuzz::write_file(path, text)) std::abort();
  hsig::fuzz::run_target(*target(), path);
  return 0;
}
