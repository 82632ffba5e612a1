// beams-design identify: from which window each code of a family is always recognised (W_id),
// the pairwise W_id matrix, and P_id(W), sigma^2_id(W) beside sigma^2(W).
#include "beams/curve.hpp"
#include "beams/identification.hpp"
#include "cli/commands.hpp"
#include "cli/identification_options.hpp"

namespace beams::cli {

int run_identify(arguments args) {
  po::options_description options("identify options");
  add_identification_options(options);
  options.add_options()("window", po::value<std::string>(), "one window width W, ticks")(
      "from", po::value<std::string>(), "start of a W range, ticks")(
      "to", po::value<std::string>(), "end of a W range, ticks (default: W_id + period)");
  add_output_options(options, "text", "text|json|csv");
  po::variables_map values;
  if (!parse("identify", "--family CODES... [--window W | --from A --to B] [options]", options,
             args, values))
    return 0;
  const output_choice output =
      read_output(values, {output_format::text, output_format::json, output_format::csv});
  const output_format format = output.format;
  const identification_setup s = identification_from(values);
  const std::optional<rational> window = optional_rational(values, "window");
  const std::optional<rational> from = optional_rational(values, "from"),
                                to = optional_rational(values, "to");
  if (window && (from || to)) throw input_error("give either --window or --from/--to, not both");
  const std::size_t n = s.family.size();

  // W_id per code, the pairwise matrix, and the analysis at the window or over the range.
  output::identification_report report{.family = output_family(s),
                                       .family_w_id = std::nullopt,
                                       .window = window,
                                       .codes = std::vector<output::code_identification>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const code& c = s.family[i];
    output::code_identification& ci = report.codes[i];
    ci.w_id = identification_window(s.family, i, s.tolerance);
    ci.pairwise.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) {
        auto self = self_identification_window(c);
        if (self) ci.pairwise[j] = rational(*self);
      } else {
        ci.pairwise[j] = pairwise_identification_window(c, s.family[j], s.tolerance);
      }
    }
  }
  report.family_w_id = family_identification_window(s.family, s.tolerance);
  for (std::size_t i = 0; i < n; ++i) {
    const code& c = s.family[i];
    output::code_identification& ci = report.codes[i];
    if (window) {
      ci.at_window = analyze_identification(s.family, i, *window, s.tolerance);
    } else {
      ci.from = from.value_or(rational(0));
      ci.to = to ? *to : (ci.w_id ? *ci.w_id : rational(c.longest_gap())) + c.period();
      ci.curve = compute_identification_curve(s.family, i, ci.from, ci.to, s.tolerance);
      ci.plain = compute_curve(c, ci.from, ci.to);
    }
  }
  switch (format) {
    case output_format::json:
      print(output::identification_json(report).dump() + "\n");
      break;
    case output_format::csv:
      print(output::identification_csv(report));
      break;
    default:
      print(output::identification_text(report, output.style));
  }
  return 0;
}

}  // namespace beams::cli
