// One window's exact analysis (joint distribution, moments, support) as text and JSON.
#include "output/analysis_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "output/text.hpp"
#include "output/units_output.hpp"

namespace beams::output {

namespace {

json support_json(const window_analysis& a) {
  json parts = json::make_array();
  for (const support_piece& p : a.support) {
    parts.push(json::make_object()
                   .set("kind", to_string(p.kind))
                   .set("er_from", exact_json(p.er_from))
                   .set("ef_from", exact_json(p.ef_from))
                   .set("er_to", exact_json(p.er_to))
                   .set("ef_to", exact_json(p.ef_to))
                   .set("weight", exact_json(p.weight))
                   .set("weight_approx", to_double(p.weight)));
  }
  return parts;
}

}  // namespace

json analysis_json(const code& c, const window_analysis& a, const unit_system& u) {
  json out = json::make_object();
  out.set("code", c.label()).set("bits", c.bits()).set("period", c.period());
  out.set("window", exact_json(a.window)).set("window_approx", to_double(a.window));
  out.set("window_units", quantity_json(a.window, u))
      .set("period_units", quantity_json(c.period(), u));
  out.set("p_detect", exact_json(a.p_detect));
  out.set("bound", exact_json(a.bound)).set("bound_approx", to_double(a.bound));
  out.set("old_bound", exact_json(cauchy_schwarz_bound(c)));
  out.set("case", a.case_label);
  if (!a.detected()) {
    out.set("bias", nullptr).set("variance", nullptr).set("support", json::make_array());
    return out;
  }
  const error_moments& m = a.moments;
  out.set("bias", exact_json(m.mean_error));
  out.set("variance", exact_json(m.var_error)).set("variance_approx", to_double(m.var_error));
  out.set("sigma_approx", std::sqrt(to_double(m.var_error)));
  out.set("moments", json::make_object()
                         .set("mean_entering", exact_json(m.mean_entering))
                         .set("mean_leaving", exact_json(m.mean_leaving))
                         .set("var_entering", exact_json(m.var_entering))
                         .set("var_leaving", exact_json(m.var_leaving))
                         .set("covariance", exact_json(m.covariance)));
  out.set("support", support_json(a));
  json units = units_json(u);
  set_variance_units(units, m.var_error, u);
  if (u.has_degrees()) {
    const rational deg = u.degrees_per_tick(), deg2 = deg * deg;
    units.set("bound_sigma_deg_approx", std::sqrt(to_double(a.bound * deg2)))
        .set("old_bound_sigma_deg_approx", std::sqrt(to_double(cauchy_schwarz_bound(c) * deg2)));
  }
  out.set("units", units);
  return out;
}

std::string analysis_text(const code& c, const window_analysis& a, const unit_system& u) {
  std::string out = fmt::format("code      {}  (period {}, longest gap {} ticks)\n", c.label(),
                                quantity_text(c.period(), u), c.longest_gap());
  out += fmt::format("units     {}\n", units_text(u));
  out += fmt::format("window    W = {}\n", quantity_text(a.window, u));
  out += fmt::format("detected  p = {}\n", exact_text(a.p_detect));
  if (!a.detected()) return out + "nothing is detected at this width: no error statistics\n";
  const error_moments& m = a.moments;
  out += fmt::format("case      {}\n", a.case_label);
  out += fmt::format("bias      E[e] = {}\n", exact_text(m.mean_error));
  out += fmt::format("variance  sigma^2 = {} ticks^2   sigma ~ {:.6g} ticks\n",
                     exact_text(m.var_error), std::sqrt(to_double(m.var_error)));
  out += fmt::format("bound     sum(g^3)/(6P) = {}   (old bound {})\n", exact_text(a.bound),
                     exact_text(cauchy_schwarz_bound(c)));
  out += fmt::format("er        mean {}  var {}\n", exact_text(m.mean_entering),
                     exact_text(m.var_entering));
  out += fmt::format("ef        mean {}  var {}\n", exact_text(m.mean_leaving),
                     exact_text(m.var_leaving));
  out += fmt::format("cov       {}\n", exact_text(m.covariance));
  out += fmt::format("us        sigma ~ {:.4g} us\n",
                     std::sqrt(to_double(m.var_error * u.tick_us() * u.tick_us())));
  if (u.has_degrees()) {
    const rational deg = u.degrees_per_tick(), deg2 = deg * deg;
    out +=
        fmt::format("degrees   sigma ~ {:.4g} deg, bound {:.4g} deg, old bound {:.4g} deg\n",
                    std::sqrt(to_double(m.var_error * deg2)), std::sqrt(to_double(a.bound * deg2)),
                    std::sqrt(to_double(cauchy_schwarz_bound(c) * deg2)));
  }
  out += "support   kind      (er, ef) from -> to                weight\n";
  for (const support_piece& p : a.support)
    out += fmt::format("          {:<9} ({}, {}) -> ({}, {})   {}\n", to_string(p.kind),
                       to_string(p.er_from), to_string(p.ef_from), to_string(p.er_to),
                       to_string(p.ef_to), exact_text(p.weight));
  return out;
}

}  // namespace beams::output
