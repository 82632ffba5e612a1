// Tests for scripts/time_readme.sh: it times the README's own commands, read from README.md.
// Only --dry-run runs here (the timing itself clones and builds from scratch).
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_dir.hpp"

#ifndef BEAMS_SOURCE_DIR
#error "BEAMS_SOURCE_DIR must name the source tree"
#endif

namespace {

struct script_run {
  int status = -1;
  std::string out;  ///< stdout and stderr together
};

script_run run_script(const std::string& arguments) {
  const std::string command =
      std::string("bash '") + BEAMS_SOURCE_DIR + "/scripts/time_readme.sh' " + arguments + " 2>&1";
  script_run r;
  std::FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The README's fenced ```sh blocks, read here independently of the script.
std::vector<std::string> sh_blocks(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::vector<std::string> blocks;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (inside && line.rfind("```", 0) == 0) {
      inside = false;
    } else if (inside) {
      blocks.back() += (blocks.back().empty() ? "" : "\n") + line;
    } else if (line == "```sh") {
      inside = true;
      blocks.emplace_back();
    }
  }
  return blocks;
}

/// The `&&` parts of a one-line command, trimmed.
std::vector<std::string> and_parts(const std::string& command) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  while (true) {
    const std::size_t at = command.find("&&", from);
    std::string part =
        command.substr(from, at == std::string::npos ? std::string::npos : at - from);
    part.erase(0, part.find_first_not_of(' '));
    part.erase(part.find_last_not_of(' ') + 1);
    parts.push_back(part);
    if (at == std::string::npos) return parts;
    from = at + 2;
  }
}

}  // namespace

TEST_SUITE("time_readme") {
  TEST_CASE("--dry-run shows the README's two commands as written, the first one step by step") {
    const std::vector<std::string> blocks = sh_blocks(std::string(BEAMS_SOURCE_DIR) + "/README.md");
    REQUIRE(blocks.size() >= 2);
    REQUIRE(blocks[0].find('\n') == std::string::npos);  // the README's first command: one line
    std::string expected = "first command:\n" + blocks[0] + "\n";
    for (const std::string& step : and_parts(blocks[0])) expected += "  step: " + step + "\n";
    expected += "second command:\n" + blocks[1] + "\n";
    const script_run r = run_script("--dry-run");
    CHECK(r.status == 0);
    CHECK(r.out == expected);
    // The steps are the install, the tool's build and the main job.
    CHECK(and_parts(blocks[0]).size() >= 3);
    CHECK(r.out.find("step: scripts/install-deps.sh\n") != std::string::npos);
  }

  TEST_CASE("the commands come from the ```sh blocks only, continuation lines joined") {
    beams::testing::scratch_dir scratch;
    const std::string readme = scratch.path("README.md");
    std::ofstream(readme) << "# x\n```bash\nnot this\n```\n```sh\nsudo a.sh &&\n  cmake -S . \\\n"
                             "    -B build && ./run --job\n```\ntext\n```sh\nscripts/test.sh\n```\n"
                             "```sh\nthird\n```\n";
    const script_run r = run_script("--readme '" + readme + "' --dry-run");
    CHECK(r.status == 0);
    CHECK(r.out ==
          "first command:\nsudo a.sh &&\n  cmake -S . \\\n    -B build && ./run --job\n"
          "  step: sudo a.sh\n  step: cmake -S . -B build\n  step: ./run --job\n"
          "second command:\nscripts/test.sh\n");
  }

  TEST_CASE("a README without two ```sh blocks, or bad arguments, are refused with status 2") {
    beams::testing::scratch_dir scratch;
    const std::string readme = scratch.path("README.md");
    std::ofstream(readme) << "```sh\nonly one\n```\n";
    script_run r = run_script("--readme '" + readme + "' --dry-run");
    CHECK(r.status == 2);
    CHECK(r.out.find("no second") != std::string::npos);
    r = run_script("--dry-rn");
    CHECK(r.status == 2);
    CHECK(r.out.find("--dry-rn") != std::string::npos);
    r = run_script("");  // no output file
    CHECK(r.status == 2);
    CHECK(r.out.find("OUT.md") != std::string::npos);
    r = run_script("--readme '" + scratch.path("missing.md") + "' --dry-run");
    CHECK(r.status == 2);
    CHECK(r.out.find("missing.md") != std::string::npos);
  }
}
