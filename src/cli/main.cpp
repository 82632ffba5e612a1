// beams-design: dispatches to the subcommands and turns errors into one line and an exit status.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "cli/commands.hpp"
#include "output/flag_names.hpp"
#include "output/printable.hpp"

#ifndef BEAMS_VERSION
#error "BEAMS_VERSION must hold the project version (CMake project(VERSION))"
#endif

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
    {"identify", "from which window each code of a family is always recognised (W_id), P_id",
     beams::cli::run_identify},
    {"decode", "which codes of a family fit measured burst and gap durations",
     beams::cli::run_decode},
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
    {"field", "a field file's map: identification, collisions, fix coverage, pose sigma",
     beams::cli::run_field},
    {"assign", "the assignment of a family's codes to a field's beacons, exact",
     beams::cli::run_assign},
};

void print_usage() {
  std::string text =
      "usage: beams-design <subcommand> [options]   (beams-design <subcommand> --help)\n"
      "       beams-design --version\n\n"
      "Exact angle-error analysis and code design for beacon-based angle measurement (BeAMS).\n\n"
      "subcommands:\n";
  for (const command& c : commands) text += fmt::format("  {:<10} {}\n", c.name, c.summary);
  beams::cli::print(text);
}

int run(const std::vector<std::string>& args) {
  if (args.empty())
    throw beams::cli::hinted_error("missing subcommand",
                                   "run 'beams-design --help' for the list of subcommands");
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") {
    print_usage();
    return 0;
  }
  if (first == "--version") {
    if (args.size() > 1)
      throw beams::input_error(fmt::format("--version takes no argument, got '{}'", args[1]));
    beams::cli::print("beams-design " BEAMS_VERSION "\n");
    return 0;
  }
  std::vector<std::string> names;
  for (const command& c : commands) {
    if (first == c.name) return c.run(beams::cli::arguments(args).subspan(1));
    names.emplace_back(c.name);
  }
  if (first.starts_with("-"))
    throw beams::input_error(fmt::format(
        "unknown option '{}' (before the subcommand only --help and --version)", first));
  throw beams::input_error(
      fmt::format("unknown subcommand '{}'{}", first,
                  beams::cli::did_you_mean(first, names, "run 'beams-design --help'")));
}

/// The one error line (and the hint of a usage error) on stderr.
void report(std::string_view message, std::string_view hint = {}) {
  std::string text = "beams-design: error: " + beams::output::printable_line(message) + "\n";
  if (!hint.empty()) text += "beams-design: hint: " + beams::output::printable_line(hint) + "\n";
  std::fputs(text.c_str(), stderr);
}

}  // namespace

int main(int argc, char** argv) {
  // An exception escaping where it cannot be caught (a noexcept function, a thread) is a bug,
  // but the user still gets one line rather than an abort message and a core dump.
  std::set_terminate([] {
    std::fputs("beams-design: error: internal error: unhandled exception (please report)\n",
               stderr);
    std::_Exit(1);
  });
  // Exit statuses: 0 done, 1 the computation or the output failed (or was partial), 2 bad input;
  // decode also 3 (ambiguous) and 4 (no code fits).
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const beams::cli::hinted_error& e) {
    report(beams::output::error_text(e), e.hint());
    return 2;
  } catch (const beams::input_error& e) {
    report(beams::output::error_text(e));
    return 2;
  } catch (const std::bad_alloc&) {
    report("out of memory: the input asks for more memory than this machine has");
    return 1;
  } catch (const std::length_error&) {
    report("out of memory: the input asks for a container larger than the implementation allows");
    return 1;
  } catch (const std::exception& e) {
    report(e.what());
    return 1;
  } catch (...) {
    report("internal error: unknown exception (please report)");
    return 1;
  }
}
