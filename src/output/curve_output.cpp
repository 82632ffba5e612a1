// The exact piecewise sigma^2(W) curve, its worst case and its mean as text, JSON and CSV.
#include "output/curve_output.hpp"

#include <fmt/format.h>

#include "beams/analysis.hpp"
#include "output/text.hpp"
#include "output/units_output.hpp"

namespace beams::output {

namespace {

json extreme_json(const curve_extreme& e) {
  return json::make_object()
      .set("exact", e.exact)
      .set("value", exact_json(e.value))
      .set("value_approx", e.approx)
      .set("where", exact_json(e.where))
      .set("where_approx", e.where_approx);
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

}  // namespace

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
      .set("units", units_json(u))
      .set("period_units", quantity_json(c.period(), u))
      .set("from_units", quantity_json(curve.from, u))
      .set("to_units", quantity_json(curve.to, u))
      .set("bound", exact_json(variance_bound(c)))
      .set("formula",
           "sigma^2(W) = (n0 + n1 W + n2 W^2 + n3 W^3) / (d0 + d1 W), W in ticks, [from, to)")
      .set("pieces", pieces)
      .set("worst", extreme_json(curve.worst))
      .set("mean", mean);
}

std::string curve_text(const code& c, const variance_curve& curve, const unit_system& u) {
  std::string out =
      fmt::format("code   {}  (period {}, longest gap {} ticks, bound {} ticks^2)\n", c.label(),
                  quantity_text(c.period(), u), c.longest_gap(), exact_text(variance_bound(c)));
  out += fmt::format("units  {}\n", units_text(u));
  out += fmt::format("range  W in [{}, {}] ticks ([{}] .. [{}]), {} pieces\n",
                     to_string(curve.from), to_string(curve.to), quantity_text(curve.from, u),
                     quantity_text(curve.to, u), curve.pieces.size());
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

}  // namespace beams::output
