// Tests for the generated receiver decoder (export --format decoder): compiled by gcc and clang
// as strict C99, and run against the library's decode on every window of random families.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "beams/robot.hpp"
#include "cli_runner.hpp"
#include "scratch_dir.hpp"
#include "output/decoder_output.hpp"

using namespace beams;

namespace {

using scratch = beams::testing::scratch_dir;

void write(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  REQUIRE(file.good());
}

std::string read(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

/// A random family of `size` distinct codes, 5..10 bits with a 0 and a 1, random symbol
/// durations, and IDs that are neither 0.. nor 1.. (so that index and ID cannot be confused).
family_file random_family(std::mt19937& rng, std::size_t size) {
  family_file f;
  f.timing = timing_in_ticks(std::uniform_int_distribution<int>(1, 3)(rng),
                             std::uniform_int_distribution<int>(1, 3)(rng), rational(1, 10));
  std::set<std::string> seen;
  while (f.beacons.size() < size) {
    const int length = std::uniform_int_distribution<int>(5, 10)(rng);
    std::string bits;
    for (int k = 0; k < length; ++k) bits += rng() % 3 == 0 ? '0' : '1';
    if (bits.find('0') == std::string::npos || bits.find('1') == std::string::npos) continue;
    if (!seen.insert(bits).second) continue;
    family_beacon b;
    b.id = 10 + 3 * static_cast<int>(f.beacons.size());
    b.bits = bits;
    f.beacons.push_back(b);
  }
  return f;
}

/// One window's observation as a line of the driver's input: decoder, n, bursts, gaps.
std::string line_of(std::size_t decoder, const std::vector<long long>& bursts,
                    const std::vector<long long>& gaps) {
  std::string line = fmt::format("{} {}", decoder, bursts.size());
  for (long long b : bursts) line += fmt::format(" {}", b);
  for (long long g : gaps) line += fmt::format(" {}", g);
  return line + "\n";
}

/// What the library says, in the driver's output format: status, index, consistent flags.
std::string expected_of(const std::vector<code>& family, const observed_durations& o,
                        const timing_model& timing) {
  for (const rational& d : o.bursts)
    if (d < 1) return "0 - " + std::string(family.size(), '0');
  for (const rational& d : o.gaps)
    if (d < 1) return "0 - " + std::string(family.size(), '0');
  const decoding d = decode(family, o, timing);
  std::string flags(family.size(), '0');
  for (std::size_t j : d.consistent) flags[j] = '1';
  if (d.identified) return fmt::format("1 {} {}", *d.identified, flags);
  return fmt::format("{} - {}", d.consistent.empty() ? 0 : 2, flags);
}

/// A C driver that reads lines of line_of() and prints "status index flags" per line.
std::string driver_of(const std::vector<std::string>& prefixes,
                      const std::vector<std::size_t>& sizes) {
  std::string d = "#include <stdio.h>\n#include <stdint.h>\n#include <stdlib.h>\n";
  for (const std::string& p : prefixes) d += fmt::format("#include \"{}_decoder.h\"\n", p);
  d += "int main(void) {\n  long decoder, n, k; int32_t b[256], g[256]; uint16_t index;\n"
       "  while (scanf(\"%ld %ld\", &decoder, &n) == 2) {\n"
       "    uint8_t status = 0; unsigned j, count = 0; char flags[64];\n"
       "    for (k = 0; k < n; ++k) { long v; if (scanf(\"%ld\", &v) != 1) return 2; b[k] = "
       "(int32_t)v; }\n"
       "    for (k = 0; k + 1 < n; ++k) { long v; if (scanf(\"%ld\", &v) != 1) return 2; g[k] = "
       "(int32_t)v; }\n"
       "    index = 9999;\n    switch (decoder) {\n";
  for (std::size_t k = 0; k < prefixes.size(); ++k)
    d += fmt::format(
        "    case {0}: status = {1}_decode(b, g, (uint16_t)n, &index); count = {2}u;\n"
        "      for (j = 0; j < count; ++j) flags[j] = {1}_consistent((uint16_t)j, b, g, "
        "(uint16_t)n) ? '1' : '0';\n"
        "      break;\n",
        k, prefixes[k], sizes[k]);
  d += "    default: return 3;\n    }\n    flags[count] = 0;\n"
       "    if (status == 1) printf(\"1 %u %s\\n\", (unsigned)index, flags);\n"
       "    else printf(\"%u - %s\\n\", (unsigned)status, flags);\n  }\n  return 0;\n}\n";
  return d;
}

bool have(const std::string& compiler) {
  return std::system(fmt::format("command -v {} >/dev/null 2>&1", compiler).c_str()) == 0;
}

}  // namespace

TEST_SUITE("decoder") {
  TEST_CASE("the generated C99 decoder agrees with decode on every window and on distortions") {
    std::mt19937 rng(18);
    scratch dir;
    std::vector<std::string> prefixes, sources;
    std::vector<std::size_t> sizes;
    std::string input, expected;
    std::size_t windows = 0, distorted = 0;
    for (int family_number = 0; family_number < 4; ++family_number) {
      const family_file f = random_family(rng, 2 + family_number % 3);
      const std::vector<code> codes = f.codes();
      ticks longest = 0;
      for (const code& c : codes) longest = std::max(longest, c.period());
      const span_variance_table table = span_variance_table_of(f, 0, 2 * longest, 3);
      // The exact receiver; 1 tick (|g - G| <= 1, b_1 <= B + 1, ...); and the whole model:
      // 1/2 tick or 15 % of the duration, the larger, with bursts 1 tick long (mark excess).
      const std::vector<timing_model> models{
          timing_model{}, timing_model{1}, timing_model{rational(1, 2), rational(3, 20), 1}};
      for (std::size_t model = 0; model < models.size(); ++model) {
        const timing_model& timing = models[model];
        const int tolerance = model == 0 ? 0 : 1;
        const std::size_t decoder = prefixes.size();
        const std::string prefix = fmt::format("f{}t{}", family_number, model);
        const output::decoder_files files =
            output::family_decoder(f, prefix, prefix + "_decoder.h", timing, table, std::nullopt);
        write(dir.path(prefix + "_decoder.h"), files.header);
        write(dir.path(prefix + "_decoder.c"), files.source);
        prefixes.push_back(prefix);
        sources.push_back(dir.path(prefix + "_decoder.c"));
        sizes.push_back(codes.size());
        // Every window at whole-tick phases over a period, at about ten widths up to two
        // periods of the longest code (identifying or not): edges are whole ticks, so these
        // are whole-tick observations.
        for (std::size_t i = 0; i < codes.size(); ++i)
          for (ticks w = 1 + tolerance; w <= 2 * longest; w += std::max<ticks>(1, longest / 5))
            for (ticks tau = 0; tau < codes[i].period(); ++tau) {
              const observed_durations o = observe_window(codes[i], rational(tau), rational(w));
              if (o.bursts.empty()) continue;
              std::vector<long long> bursts, gaps;
              for (const rational& b : o.bursts)
                bursts.push_back(static_cast<long long>(numerator(b)));
              for (const rational& g : o.gaps) gaps.push_back(static_cast<long long>(numerator(g)));
              input += line_of(decoder, bursts, gaps);
              expected += expected_of(codes, o, timing) + "\n";
              ++windows;
              // A distortion of every duration by -2..2 ticks: within the model for the
              // tolerance-1 decoder when by at most 1, outside it otherwise (both must agree).
              observed_durations d;
              for (long long& b : bursts) {
                b += std::uniform_int_distribution<int>(-2, 2)(rng);
                d.bursts.push_back(rational(b));
              }
              for (long long& g : gaps) {
                g += std::uniform_int_distribution<int>(-2, 2)(rng);
                d.gaps.push_back(rational(g));
              }
              input += line_of(decoder, bursts, gaps);
              expected += expected_of(codes, d, timing) + "\n";
              ++distorted;
            }
      }
    }
    std::string driver = driver_of(prefixes, sizes);
    write(dir.path("driver.c"), driver);
    write(dir.path("input.txt"), input);
    std::string all_sources;
    for (const std::string& s : sources) all_sources += " '" + s + "'";
    for (const std::string compiler : {"gcc", "clang"}) {
      if (!have(compiler)) {
        WARN_MESSAGE(compiler != "gcc", compiler,
                     " not found: the decoder is not compiled with it");
        continue;
      }
      // The decoder itself compiles with every warning as an error; the driver (test code,
      // with stdio) is compiled alongside.
      const std::string compile = fmt::format(
          "{0} -std=c99 -Wall -Wextra -pedantic -Werror -Wconversion -Wsign-conversion -c{1} "
          "-I'{2}' 2>'{2}/cc.txt' && {0} -std=c99 -o '{2}/decoder_{0}' '{2}/driver.c' *.o "
          "-I'{2}' 2>>'{2}/cc.txt'",
          compiler, all_sources, dir.dir);
      const int status = std::system(fmt::format("cd '{}' && {}", dir.dir, compile).c_str());
      INFO(read(dir.path("cc.txt")));
      REQUIRE(status == 0);
      REQUIRE(std::system(fmt::format("'{0}/decoder_{1}' <'{0}/input.txt' >'{0}/out.txt'", dir.dir,
                                      compiler)
                              .c_str()) == 0);
      const std::string got = read(dir.path("out.txt"));
      std::istringstream got_lines(got), expected_lines(expected), input_lines(input);
      std::string a, b, in;
      std::size_t disagreements = 0, lines = 0;
      while (std::getline(expected_lines, b)) {
        std::getline(input_lines, in);
        if (!std::getline(got_lines, a) || a != b) {
          if (++disagreements <= 5)
            MESSAGE(compiler, ": input '", in, "': C '", a, "', library '", b, "'");
        }
        ++lines;
      }
      CHECK(lines == windows + distorted);
      CHECK(disagreements == 0);
      std::system(fmt::format("rm -f '{}'/*.o", dir.dir).c_str());
    }
    MESSAGE(windows, " windows and ", distorted, " distortions, each decoded by C and the library");
    CHECK(windows > 1000);
  }

  TEST_CASE("the sigma_id^2 lookup is the worst of the exact curve over the windows of a span") {
    std::mt19937 rng(7);
    const family_file f = random_family(rng, 3);
    const std::vector<code> codes = f.codes();
    const span_variance_table table = span_variance_table_of(f, 4, 20, 4);
    CHECK(table.step == 4);
    for (std::size_t i = 0; i < codes.size(); ++i)
      for (std::size_t k = 0; k < table.cells; ++k) {
        // An independent check: sigma_id^2 at whole windows of the cell's reach never
        // exceeds the entry, and the entry is undefined only when none of them identifies.
        const ticks lo = 4 + 4 * static_cast<ticks>(k), hi = lo + 4 + table.reach[i];
        bool identified = false;
        for (ticks w = lo; w <= hi; ++w) {
          const identification_analysis a = analyze_identification(codes, i, rational(w));
          if (a.p_identify == 0) continue;
          identified = true;
          REQUIRE(table.worst[i][k].has_value());
          CHECK(to_double(a.identified.moments.var_error) <= *table.worst[i][k] * (1 + 1e-12));
        }
        if (!identified && table.worst[i][k]) {
          // Only a window between whole ticks identifies: allowed, but rare; say so.
          MESSAGE("beacon ", i, " cell ", k, ": identified only between whole-tick windows");
        }
      }
  }

  TEST_CASE("export --format decoder writes the pair; bad requests are one line, status 2") {
    scratch dir;
    const std::string family = dir.path("f.json");
    std::mt19937 rng(3);
    write(family, family_json(random_family(rng, 3)).dump());
    auto ok = beams::testing::run_cli({"export", "--family", family, "--format", "decoder",
                                       "--output", dir.path("robot.c"), "--turret-rps", "10",
                                       "--span-cells", "2", "--prefix", "robot"});
    INFO(ok.output);
    REQUIRE(ok.status == 0);
    const std::string header = read(dir.path("robot.h")), source = read(dir.path("robot.c"));
    CHECK(source.find("#include \"robot.h\"") != std::string::npos);
    CHECK(header.find("double robot_sigma2_deg2(uint16_t index, int32_t span);") !=
          std::string::npos);
    CHECK(header.find("ROBOT_ROBOT") == std::string::npos);
    for (const auto& bad : std::vector<std::vector<std::string>>{
             {"--format", "decoder"},
             {"--format", "decoder", "--output", dir.path("robot.txt")},
             {"--format", "decoder", "--output", dir.path("x.c"), "--span-cells", "0"},
             {"--format", "decoder", "--output", dir.path("x.c"), "--prefix", "9x"}}) {
      std::vector<std::string> args{"export", "--family", family};
      args.insert(args.end(), bad.begin(), bad.end());
      const auto outcome = beams::testing::run_cli(args);
      CHECK(outcome.status == 2);
      CHECK(std::count(outcome.err.begin(), outcome.err.end(), '\n') == 1);
    }
  }
}
