// beams-design: dispatches to the subcommands and turns errors into one line and an exit status.
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "cli/commands.hpp"

namespace {

struct command {
  const char* name;
  const char* summary;
  int (*run)(beams::cli::arguments);
};

constexpr command commands[] = {
    {"analyze", "exact joint (er, ef) distribution and variance for one code and window",
     beams::cli::run_analyze},
    {"curve", "exact piecewise sigma^2(W) on a window range, its worst case and mean",
     beams::cli::run_curve},
    {"table", "sigma and sigma^2 sampled against W, as CSV or a C header for a Kalman filter",
     beams::cli::run_table},
    {"plot", "SVG pictures: the variance curve, the joint support", beams::cli::run_plot},
    {"simulate", "what a real turret with a fixed period observes (lattice, Monte Carlo)",
     beams::cli::run_simulate},
    {"turret", "rank turret periods by the worst excess of the variance over the bound",
     beams::cli::run_turret},
    {"candidates", "list or count the codes allowed by the receiver constraints",
     beams::cli::run_candidates},
    {"search", "exhaustive search for the best code families, exact scores",
     beams::cli::run_search},
    {"verify", "settle the report's optimality claim under named constraint sets",
     beams::cli::run_verify},
    {"check", "validate a family file: limits, rotations, distance, scores, rank vs the optimum",
     beams::cli::run_check},
    {"export", "a family file as a firmware C header, one static const table per beacon",
     beams::cli::run_export},
};

void print_usage(std::FILE* out) {
  std::string text =
      "usage: beams-design <subcommand> [options]   (beams-design <subcommand> --help)\n\n"
      "Exact angle-error analysis and code design for beacon-based angle measurement (BeAMS).\n\n"
      "subcommands:\n";
  for (const command& c : commands) text += fmt::format("  {:<10} {}\n", c.name, c.summary);
  std::fputs(text.c_str(), out);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_usage(stderr);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(stdout);
    return 0;
  }
  try {
    for (const command& c : commands)
      if (args[0] == c.name) return c.run(beams::cli::arguments(args).subspan(1));
    std::string names;
    for (const command& c : commands)
      names += fmt::format("{}{}", names.empty() ? "" : ", ", c.name);
    throw beams::input_error(
        fmt::format("unknown subcommand '{}' (expected one of: {})", args[0], names));
  } catch (const beams::input_error& e) {
    std::fprintf(stderr, "beams-design: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "beams-design: error: %s\n", e.what());
    return 1;
  }
}
