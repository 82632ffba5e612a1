// Shared command-line plumbing: option parsing, code and window options, output formats.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "beams/code.hpp"
#include "beams/error.hpp"
#include "beams/exact_real.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "beams/table.hpp"
#include "output/text.hpp"

namespace beams::cli {

namespace po = boost::program_options;

using arguments = std::span<const std::string>;

/// A usage error whose one line is followed by one hint line (a bare `beams-design`, a `plot`
/// without its picture): still exit status 2.
class hinted_error : public input_error {
 public:
  hinted_error(const std::string& message, std::string hint)
      : input_error(message), hint_(std::move(hint)) {}
  const std::string& hint() const { return hint_; }

 private:
  std::string hint_;
};

/// " (did you mean 'x'?)" for the name in `names` closest to the misspelt `typed` (edit
/// distance with transpositions, at most a third of the length; or the only name `typed` begins),
/// else " (" + fallback + ")" when a fallback is given, else "".
std::string did_you_mean(std::string_view typed, const std::vector<std::string>& names,
                         std::string_view fallback = {});

/// Parses `args` against `options` (plus --help). Returns false when --help was printed and
/// the command should exit 0. Unknown options and bad values throw input_error.
bool parse(std::string_view command, std::string_view usage, const po::options_description& options,
           arguments args, po::variables_map& values);

enum class output_format { text, json, csv, md, header, decoder };

/// Parses --format; `allowed` lists the formats this subcommand writes.
output_format parse_format(std::string_view text, std::initializer_list<output_format> allowed);
const char* format_name(output_format format);

/// The output options every subcommand that prints tables shares, one mechanism: --format
/// (`fallback` the default, `help` the formats it writes, e.g. "table|json|csv") and --exact
/// (text tables show the exact rationals beside the decimals; JSON and CSV always have them).
void add_output_options(po::options_description& options, const std::string& fallback,
                        const std::string& help);

/// What add_output_options parsed: the format (one of `allowed`) and the text style.
struct output_choice {
  output_format format = output_format::text;
  output::text_style style;
};
output_choice read_output(const po::variables_map& values,
                          std::initializer_list<output_format> allowed);

/// The items of a list option given as several tokens and/or comma-separated ("a,b" "c");
/// empty items are dropped.
std::vector<std::string> split_list(const std::vector<std::string>& tokens);

/// Reads a rational option (W in ticks and the like); `name` is the option, for messages.
rational rational_option(const po::variables_map& values, const std::string& name);
std::optional<rational> optional_rational(const po::variables_map& values, const std::string& name);

/// Reads a whole number 0..2^64-1 written in decimal digits only (no sign: "-1" does not wrap).
std::uint64_t unsigned_option(const po::variables_map& values, const std::string& name);


/// Exact values as text and JSON: the output layer's (output/text.hpp).
using output::exact_json;
using output::exact_text;

/// Writes text to stdout; throws on a write error (a closed pipe is not a silent success).
void print(std::string_view text);

/// Writes `text` to the file `path` given to the option `what` (e.g. "--output"), atomically
/// (output/atomic_file.hpp: a failed or interrupted write leaves the previous file); "-" means
/// standard output.
void write_output_file(const std::string& what, const std::string& path, std::string_view text);

}  // namespace beams::cli
