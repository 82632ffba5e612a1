// beams-design identify: from which window each code of a family is always recognised (W_id),
// the pairwise W_id matrix, and P_id(W), sigma^2_id(W) beside sigma^2(W).
#include <fmt/format.h>

#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "cli/commands.hpp"
#include "cli/identification_options.hpp"
#include "cli/unit_options.hpp"

namespace beams::cli {

int run_identify(arguments args) {
  po::options_description options("identify options");
  add_identification_options(options);
  add_window_options(options, true);
  add_output_options(options, "text", "text|json|csv");
  po::variables_map values;
  if (!parse("identify",
             "--family CODES... [--window W | --from A --to B] [options]\n\nWindows in ticks "
             "(--window), us (--window-us) or degrees (--window-deg, with a turret speed); the "
             "same for --from and --to.",
             options, args, values))
    return 0;
  const output_choice output =
      read_output(values, {output_format::text, output_format::json, output_format::csv});
  const output_format format = output.format;
  const identification_setup s = identification_from(values);
  const window_choice windows = read_windows(values, s.units);
  const std::optional<rational>&window = windows.window, &from = windows.from, &to = windows.to;
  check_identification_family(s, "identify");
  const std::size_t n = s.family.size();

  // W_id per code, the pairwise matrix, and the analysis at the window or over the range.
  output::identification_report report{.family = output_family(s),
                                       .family_w_id = std::nullopt,
                                       .window = window,
                                       .codes = std::vector<output::code_identification>(n),
                                       .margin_from = std::nullopt,
                                       .margin = std::nullopt};
  for (std::size_t i = 0; i < n; ++i) {
    const code& c = s.family[i];
    output::code_identification& ci = report.codes[i];
    ci.w_id = identification_window(s.family, i, s.timing);
    ci.pairwise.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) {
        auto self = self_identification_window(c);
        if (self) ci.pairwise[j] = rational(*self);
      } else {
        ci.pairwise[j] = pairwise_identification_window(c, s.family[j], s.timing);
      }
    }
  }
  report.family_w_id = family_identification_window(s.family, s.timing);
  // The margin from the narrowest width asked about: the window, or the range's start.
  if (window)
    report.margin_from = *window;
  else if (from && *from > 0)
    report.margin_from = *from;
  if (report.margin_from) report.margin = family_margin(s.family, *report.margin_from, s.timing);
  // The ranges first, and their size, so that nothing runs for hours.
  double total = 0;
  std::string given;
  for (std::size_t i = 0; i < n; ++i) {
    const code& c = s.family[i];
    output::code_identification& ci = report.codes[i];
    if (window) {
      if (*window < 0) continue;  // refused by the analysis, naming the window
      given = quantity_flag(values, "window");
      total += check_identification_work(s, i, std::nullopt, *window, "identify", given,
                                         "narrow --window");
      continue;
    }
    ci.from = from.value_or(rational(0));
    ci.to = to ? *to : (ci.w_id ? *ci.w_id : rational(c.longest_gap())) + c.period();
    if (ci.from < 0 || ci.to < ci.from) continue;  // refused by the curve, naming them
    given = to ? fmt::format("{} {}", quantity_as_typed(values, "from").value_or("--from 0"),
                             quantity_flag(values, "to"))
               : fmt::format("the default range {}..{} (W_id + period)", to_string(ci.from),
                             to_string(ci.to));
    total += check_identification_work(s, i, ci.from, ci.to, "identify", given,
                                       to ? "narrow --from/--to" : "give a narrower --to");
  }
  check_identification_total(total, s, "identify", given);
  for (std::size_t i = 0; i < n; ++i) {
    const code& c = s.family[i];
    output::code_identification& ci = report.codes[i];
    if (window) {
      ci.at_window = analyze_identification(s.family, i, *window, s.timing);
    } else {
      ci.curve = compute_identification_curve(s.family, i, ci.from, ci.to, s.timing);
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
