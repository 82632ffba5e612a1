// The command line's own conveniences: --version, "did you mean", -o - and atomic output files.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

#ifndef BEAMS_SOURCE_DIR
#error "BEAMS_SOURCE_DIR must name the source tree"
#endif

namespace fs = std::filesystem;
using beams::testing::run_cli;

namespace {

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The version written in the top CMakeLists.txt's project() call, read independently.
std::string project_version() {
  const std::string cmake = file_text(fs::path(BEAMS_SOURCE_DIR) / "CMakeLists.txt");
  std::smatch match;
  REQUIRE(std::regex_search(cmake, match, std::regex(R"(project\(\s*\w+\s+VERSION\s+([0-9.]+))")));
  return match[1];
}

}  // namespace

TEST_SUITE("cli_usage") {
  TEST_CASE("--version prints the project version on one line") {
    const auto r = run_cli("--version");
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK(r.out == "beams-design " + project_version() + "\n");
  }

  TEST_CASE("--help mentions --version") {
    const auto r = run_cli("--help");
    CHECK(r.status == 0);
    CHECK(r.out.find("--version") != std::string::npos);
  }

  TEST_CASE("a misspelt subcommand gets the closest name") {
    const std::pair<const char*, const char*> typos[] = {
        {"anlyze", "analyze"},    {"analyse", "analyze"}, {"curv", "curve"},
        {"simualte", "simulate"}, {"turet", "turret"},    {"candidate", "candidates"},
        {"serch", "search"},      {"verfiy", "verify"},   {"tabel", "table"}};
    for (const auto& [typed, meant] : typos) {
      CAPTURE(typed);
      const auto r = run_cli(typed);
      CHECK(r.status == 2);
      CHECK(r.err == "beams-design: error: unknown subcommand '" + std::string(typed) +
                         "' (did you mean '" + meant + "'?)\n");
    }
  }

  TEST_CASE("a name far from every subcommand gets no guess, only the pointer to --help") {
    const auto r = run_cli("xyzzy");
    CHECK(r.status == 2);
    CHECK(r.err == "beams-design: error: unknown subcommand 'xyzzy' (run 'beams-design --help')\n");
  }

  TEST_CASE("a misspelt option gets the closest option of that subcommand") {
    const std::pair<const char*, const char*> typos[] = {
        {"analyze --code 1101 --windw 2", "--window"},
        {"analyze --code 1101 --window 2 --fromat json", "--format"},
        {"search --ncode 2", "--ncodes"},
        {"turret --period 5", "--periods"},
        {"simulate --code 1101 --turret-perod 3", "--turret-period"},
        {"candidates --length 8 --max-zero-runs 2", "--max-zero-run"},
        {"table --code 1101 --summay", "--summary"}};
    for (const auto& [args, meant] : typos) {
      CAPTURE(args);
      const auto r = run_cli(args);
      CHECK(r.status == 2);
      CHECK(r.out.empty());
      CHECK(r.err.find("(did you mean '" + std::string(meant) + "'?)\n") != std::string::npos);
    }
    const auto far = run_cli("curve --code 1101 --zzzzzz 1");
    CHECK(
        far.err ==
        "beams-design: error: curve: unknown option '--zzzzzz' (see beams-design curve --help)\n");
  }

  TEST_CASE("plot -o - writes the picture to standard output, not to a file named -") {
    const fs::path folder = fs::temp_directory_path() / "beams_cli_dash";
    fs::create_directories(folder);
    const fs::path here = fs::current_path();
    fs::current_path(folder);
    const auto r = run_cli("plot curve --code 1101 -o -");
    fs::current_path(here);
    CHECK(r.status == 0);
    CHECK((r.out.starts_with("<svg") || r.out.starts_with("<?xml")));
    CHECK(!fs::exists(folder / "-"));
    fs::remove_all(folder);
  }

  TEST_CASE("plot -o replaces the previous file whole, and a refused run leaves it") {
    const fs::path folder = fs::temp_directory_path() / "beams_cli_atomic";
    fs::remove_all(folder);
    fs::create_directories(folder);
    const fs::path target = folder / "curve.svg";
    std::ofstream(target) << "previous";
    const auto refused = run_cli({"plot", "curve", "--code", "1101", "--to", "-1", "-o", target});
    CHECK(refused.status == 2);
    CHECK(file_text(target) == "previous");
    const auto done = run_cli({"plot", "curve", "--code", "1101", "-o", target});
    CHECK(done.status == 0);
    CHECK(done.out.empty());
    const std::string svg = file_text(target);
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find("</svg>") != std::string::npos);
    // The same picture as on standard output, and no temporary file left beside it.
    CHECK(svg == run_cli("plot curve --code 1101").out);
    CHECK(std::distance(fs::directory_iterator(folder), fs::directory_iterator()) == 1);
    fs::remove_all(folder);
  }

  TEST_CASE("simulate --plot writes its picture through the same atomic path") {
    const fs::path folder = fs::temp_directory_path() / "beams_cli_simplot";
    fs::remove_all(folder);
    fs::create_directories(folder);
    const fs::path target = folder / "sim.svg";
    const auto r = run_cli({"simulate", "--code", "1101", "--turret-period", "3", "--from", "1",
                            "--to", "4", "--plot", target, "--title", "T"});
    CHECK(r.status == 0);
    CHECK(file_text(target).find("</svg>") != std::string::npos);
    CHECK(std::distance(fs::directory_iterator(folder), fs::directory_iterator()) == 1);
    fs::remove_all(folder);
  }
}
