// The tool version every output file carries (docs/file-formats.md): the
// project version and the git revision the binary was built from.
#include "libdem/core/cli.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>

namespace {
// stdout of a shell command (empty if it cannot run).
std::string command_output(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe.get())) out += buf.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}
} // namespace

TEST_CASE("tool version names the project version and a revision", "[version]") {
  const std::string v = dem::tool_version();
  INFO(v);
  REQUIRE(std::regex_match(v, std::regex(R"(\d+\.\d+\.\d+ \(git ([0-9a-f]{12}(\+dirty)?|unknown)\))")));
}

// The revision is taken at build time: a test binary built after the last
// commit names that commit (before cmake/write_version.cmake it kept the
// revision of the last configure).
TEST_CASE("tool version is the revision of the source tree it was built from", "[version]") {
  const std::string src = DEM_SOURCE_DIR;
  if (!std::filesystem::exists(src + "/.git")) {
    SUCCEED("not a git checkout: the revision is 'unknown'");
    return;
  }
  const std::string head = command_output("git -C '" + src + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (head.size() != 12) {
    SUCCEED("git is not available to the test");
    return;
  }
  const std::string v = dem::tool_version();
  INFO(v << " vs HEAD " << head);
  CHECK(v.find("(git " + head) != std::string::npos);
}
