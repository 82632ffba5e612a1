// beams-design curve: the exact piecewise sigma^2(W), its worst case and its mean.
#include <fmt/format.h>

#include "beams/analysis.hpp"
#include "beams/curve.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "output/units_output.hpp"

namespace beams::cli {

namespace {

json extreme_json(const curve_extreme& e) {
  return json::make_object()
      .set("exact", e.exact)
      .set("value", exact_json(e.value))
      .set("value_approx", e.approx)
      .set("where", exact_json(e.where))
      .set("where_approx", e.where_approx);
}

json curve_json(const code& c, const variance_curve& curve, const unit_system& u) {
  json pieces = json::make_array();
  for (const curve_piece& p : curve.pieces) {
    json numerator = json::make_array(), denominator = json::make_array();
    for (const rational& k : p.numerator) numerator.push(exact_json(k));
    for (const rational& k : p.denominator) denominator.push(exact_json(k));
    pieces.push(json::make_object()
                    .set("from", exact_json(p.from))
                    .set("to", exact_json(p.to))
                    .set("case", p.case_label)
                    .set("numerator", numerator)
                    .set("denominator", denominator));
  }
  json mean = json::make_object().set("exact", curve.mean.exact);
  mean.set("value", curve.mean.exact ? exact_json(curve.mean.value) : json())
      .set("value_approx", curve.mean.approx);
  return json::make_object()
      .set("code", c.label())
      .set("bits", c.bits())
      .set("period", c.period())
      .set("longest_gap", c.longest_gap())
      .set("from", exact_json(curve.from))
      .set("to", exact_json(curve.to))
      .set("units", output::units_json(u))
      .set("period_units", output::quantity_json(c.period(), u))
      .set("from_units", output::quantity_json(curve.from, u))
      .set("to_units", output::quantity_json(curve.to, u))
      .set("bound", exact_json(variance_bound(c)))
      .set("formula",
           "sigma^2(W) = (n0 + n1 W + n2 W^2 + n3 W^3) / (d0 + d1 W), W in ticks, [from, to)")
      .set("pieces", pieces)
      .set("worst", extreme_json(curve.worst))
      .set("mean", mean);
}

std::string polynomial_text(const curve_piece& p) {
  std::string num;
  for (int k = 3; k >= 0; --k) {
    if (p.numerator[k] == 0) continue;
    rational magnitude = p.numerator[k] < 0 ? rational(-p.numerator[k]) : p.numerator[k];
    const char* sign =
        p.numerator[k] < 0 ? (num.empty() ? "-" : " - ") : (num.empty() ? "" : " + ");
    num += fmt::format("{}{}{}", sign, to_string(magnitude),
                       k == 0 ? "" : (k == 1 ? " W" : fmt::format(" W^{}", k)));
  }
  if (num.empty()) num.push_back('0');  // not = "0": GCC 12 -Wrestrict false positive
  if (p.denominator[1] == 0)
    return p.denominator[0] == 1 ? num : fmt::format("({}) / {}", num, to_string(p.denominator[0]));
  return fmt::format("({}) / ({} + {} W)", num, to_string(p.denominator[0]),
                     to_string(p.denominator[1]));
}

std::string curve_text(const code& c, const variance_curve& curve, const unit_system& u) {
  std::string out =
      fmt::format("code   {}  (period {}, longest gap {} ticks, bound {} ticks^2)\n", c.label(),
                  output::quantity_text(c.period(), u), c.longest_gap(), exact_text(variance_bound(c)));
  out += fmt::format("units  {}\n", output::units_text(u));
  out += fmt::format("range  W in [{}, {}] ticks ([{}] .. [{}]), {} pieces\n",
                     to_string(curve.from), to_string(curve.to), output::quantity_text(curve.from, u),
                     output::quantity_text(curve.to, u), curve.pieces.size());
  out += fmt::format(
      "worst  sigma^2 = {} at W = {}{}\n", exact_text(curve.worst.value),
      exact_text(curve.worst.where),
      curve.worst.exact
          ? ""
          : fmt::format("  (numeric maximum {:.12g} at W ~ {:.9g}: a root of a cubic, not exact)",
                        curve.worst.approx, curve.worst.where_approx));
  if (curve.mean.exact)
    out += fmt::format("mean   {}\n", exact_text(curve.mean.value));
  else
    out += fmt::format(
        "mean   ~ {:.12g}  (floating point: the range reaches below the longest gap, where a "
        "logarithm appears)\n",
        curve.mean.approx);
  out += "pieces  from        to          case   sigma^2(W)\n";
  for (const curve_piece& p : curve.pieces)
    out += fmt::format("        {:<11} {:<11} {:<6} {}\n", to_string(p.from), to_string(p.to),
                       p.case_label, polynomial_text(p));
  return out;
}

std::string curve_csv(const variance_curve& curve) {
  std::string out = "from,to,case,n0,n1,n2,n3,d0,d1\n";
  for (const curve_piece& p : curve.pieces)
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", to_string(p.from), to_string(p.to),
                       p.case_label, to_string(p.numerator[0]), to_string(p.numerator[1]),
                       to_string(p.numerator[2]), to_string(p.numerator[3]),
                       to_string(p.denominator[0]), to_string(p.denominator[1]));
  return out;
}

}  // namespace

int run_curve(arguments args) {
  po::options_description options("curve options");
  add_code_list_options(options, false);
  add_turret_speed_options(options, "for a range in degrees");
  add_quantity_option(options, "from", "start of the W range (default 0)");
  add_quantity_option(options, "to", "end of the W range (default longest gap + period)");
  options.add_options()("format", po::value<std::string>()->default_value("text"), "text|json|csv");
  po::variables_map values;
  const std::string usage = fmt::format(
      "(--code BITS | --family FILE [--id K]) [--from A] [--to B] [options]\n\nUnits: symbols "
      "default to BeAMS (30.8 us = 308 ticks of 0.1 us); the range in ticks (--from),\nus "
      "(--from-us) or degrees (--from-deg); sigma^2(W) with W in ticks, sigma^2 in ticks^2.\n\n"
      "size limit: a code with G gaps over a range of K periods needs about G^2 (K + 1) <= {} gap "
      "pairs\n(about 1000 gaps over one period); a longer code is refused before any work",
      max_curve_gap_pairs);
  if (!parse("curve", usage, options, args, values)) return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const code_list codes = read_code_list(values, true);
  const code& c = codes.codes.front();
  const unit_system& u = codes.units;
  rational from = read_quantity(values, "from", u).value_or(rational(0));
  rational to = read_quantity(values, "to", u).value_or(default_window_range(c).to);
  variance_curve curve = compute_curve(c, from, to);
  switch (format) {
    case output_format::json:
      print(curve_json(c, curve, u).dump() + "\n");
      break;
    case output_format::csv:
      print(curve_csv(curve));
      break;
    default:
      print(curve_text(c, curve, u));
  }
  return 0;
}

}  // namespace beams::cli
