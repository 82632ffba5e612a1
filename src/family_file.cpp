// A code family on disk: writing and reading the versioned JSON file, and its C header.
#include "beams/family_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>
#include <tuple>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "beams/text_file.hpp"
#include "json_reader.hpp"

namespace beams {

namespace {

json exact(const rational& value) {
  return json(to_string(value));
}

std::uint64_t mask_of(std::string_view bits) {
  std::uint64_t mask = 0;
  for (char b : bits) mask = (mask << 1) | (b == '1' ? 1u : 0u);
  return mask;
}

// ---- reading -------------------------------------------------------------------------------

// The file's reader (src/json_reader.hpp) and the one member kind only family files have.
struct reader : detail::json_reader {
  explicit reader(std::string_view source) : json_reader("family file", source) {}
  exact_real exact_value(const json& value, std::string_view where) const {
    if (value.is_number()) return exact_rational(value, where);
    try {
      return parse_exact_real(string(value, where), where);
    } catch (const input_error& e) {
      fail(where, e.what());
    }
  }
};

}  // namespace

exact_real parse_exact_real(std::string_view text, std::string_view what) {
  auto bad = [&]() -> input_error {
    return input_error(fmt::format("invalid {} '{}': expected p/q or a + b*sqrt(m)", what, text));
  };
  const std::string_view sqrt_open = "*sqrt(";
  const auto s = text.find(sqrt_open);
  if (s == std::string_view::npos) return parse_rational(text, what);
  if (text.empty() || text.back() != ')') throw bad();
  const std::string_view radicand =
      text.substr(s + sqrt_open.size(), text.size() - 1 - s - sqrt_open.size());
  if (radicand.empty() || radicand.find_first_not_of("0123456789") != std::string_view::npos)
    throw bad();
  const big_int m{std::string(radicand)};
  std::string_view head = text.substr(0, s);  // "a + b", "a - b", "b", "-b"
  rational a = 0, b;
  const auto plus = head.rfind(" + "), minus = head.rfind(" - ");
  const auto op = plus != std::string_view::npos ? plus : minus;
  if (op != std::string_view::npos) {
    a = parse_rational(head.substr(0, op), what);
    b = parse_rational(head.substr(op + 3), what);
    if (b < 0) throw bad();
    if (op == minus && plus == std::string_view::npos) b = -b;
  } else {
    b = parse_rational(head, what);
  }
  return exact_real(a, b, m);
}

std::vector<code> family_file::codes() const {
  std::vector<code> out;
  for (const family_beacon& b : beacons)
    out.push_back(code::from_bits(b.bits, timing.t1, timing.t0));
  return out;
}

void set_identification_windows(family_file& family) {
  const std::vector<code> codes = family.codes();
  family.w_id.reset();
  bool all_known = true;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    family.beacons[i].w_id = identification_window(codes, i, family.design.timing);
    if (!family.beacons[i].w_id)
      all_known = false;
    else if (!family.w_id || *family.beacons[i].w_id > *family.w_id)
      family.w_id = family.beacons[i].w_id;
  }
  if (!all_known) family.w_id.reset();
  family.margin.reset();
  if (family.design.identify_from)
    family.margin = family_margin(codes, *family.design.identify_from, family.design.timing);
}

json timing_model_json(const timing_model& timing, const rational& tick_us) {
  return json::make_object()
      .set("tolerance_ticks", exact(timing.tolerance))
      .set("tolerance_us", exact(timing.tolerance * tick_us))
      .set("tolerance_rel", exact(timing.relative))
      .set("mark_excess_ticks", exact(timing.mark_excess))
      .set("mark_excess_us", exact(timing.mark_excess * tick_us))
      .set("ideal", timing.ideal());
}

std::vector<run> transmitted_runs(std::string_view bits, const symbol_timing& timing) {
  std::vector<run> runs;
  for (char b : bits) {
    const bool on = b == '1';
    const ticks d = on ? timing.t1 : timing.t0;
    if (!runs.empty() && runs.back().on == on)
      runs.back().duration += d;
    else
      runs.push_back({on, d});
  }
  return runs;
}

json family_json(const family_file& f) {
  json out = json::make_object();
  out.set("format", family_file_format).set("version", f.version);
  out.set("provenance", json::make_object()
                            .set("tool", f.provenance.tool)
                            .set("tool_version", f.provenance.tool_version)
                            .set("command_line", f.provenance.command_line)
                            .set("source", f.provenance.source));
  out.set("timing", json::make_object()
                        .set("tick_us", to_string(f.timing.tick_us))
                        .set("t1_ticks", f.timing.t1)
                        .set("t0_ticks", f.timing.t0)
                        .set("t1_us", to_string(f.timing.t1_us()))
                        .set("t0_us", to_string(f.timing.t0_us())));
  if (f.limits) {
    auto opt = [](const std::optional<rational>& v) {
      return v ? json(to_string(*v)) : json(nullptr);
    };
    const family_limits& l = *f.limits;
    out.set("limits", json::make_object()
                          .set("burst_min_us", opt(l.burst_min_us))
                          .set("burst_max_us", opt(l.burst_max_us))
                          .set("gap_min_us", opt(l.gap_min_us))
                          .set("gap_max_us", opt(l.gap_max_us))
                          .set("max_zero_run", l.max_zero_run ? json(*l.max_zero_run) : json()));
  } else {
    out.set("limits", nullptr);
  }
  if (f.window_from && f.window_to)
    out.set("window", json::make_object()
                          .set("from_ticks", exact(*f.window_from))
                          .set("to_ticks", exact(*f.window_to)));
  else
    out.set("window", nullptr);
  json scores = json::make_object();
  scores.set("unit", "ticks^2");
  scores.set("worst", f.worst ? json(f.worst->to_string()) : json());
  scores.set("worst_approx", f.worst ? json(f.worst->to_double()) : json());
  scores.set("mean", f.mean ? exact(*f.mean) : json());
  scores.set("mean_approx", f.mean ? json(to_double(*f.mean)) : json());
  out.set("scores", scores);
  out.set("w_id_ticks", f.w_id ? exact(*f.w_id) : json());
  auto opt_exact = [](const std::optional<rational>& v) { return v ? exact(*v) : json(); };
  const family_design& d = f.design;
  json design = json::make_object();
  design.set("timing", timing_model_json(d.timing, f.timing.tick_us))
      .set("identify_from_ticks", opt_exact(d.identify_from))
      .set("turret_rps", d.turret_rps_from && d.turret_rps_to
                             ? json::make_object()
                                   .set("from", exact(*d.turret_rps_from))
                                   .set("to", exact(*d.turret_rps_to))
                             : json())
      .set("min_distance", d.min_distance)
      .set("constant_weight", d.constant_weight)
      .set("lengths", d.length_from && d.length_to
                          ? json::make_object().set("from", *d.length_from).set("to", *d.length_to)
                          : json());
  out.set("design", design);
  out.set("margin", f.margin ? json::make_object()
                                   .set("tolerance_ticks", opt_exact(f.margin->tolerance))
                                   .set("tolerance_us", f.margin->tolerance
                                                            ? exact(*f.margin->tolerance *
                                                                    f.timing.tick_us)
                                                            : json())
                                   .set("attained", f.margin->attained)
                                   .set("code", static_cast<long long>(f.margin->code))
                                   .set("against", static_cast<long long>(f.margin->against))
                             : json());
  json beacons = json::make_array();
  for (const family_beacon& b : f.beacons) {
    const code c = code::from_bits(b.bits, f.timing.t1, f.timing.t0);
    json item = json::make_object();
    item.set("id", b.id).set("bits", b.bits).set("length", static_cast<long long>(b.bits.size()));
    item.set("weight", static_cast<long long>(std::count(b.bits.begin(), b.bits.end(), '1')));
    if (b.bits.size() <= 64) item.set("mask", fmt::format("0x{:X}", mask_of(b.bits)));
    item.set("period_ticks", c.period()).set("period_us", to_string(c.period() * f.timing.tick_us));
    item.set("worst", b.worst ? json(b.worst->to_string()) : json());
    item.set("worst_approx", b.worst ? json(b.worst->to_double()) : json());
    item.set("mean", b.mean ? exact(*b.mean) : json());
    item.set("mean_approx", b.mean ? json(to_double(*b.mean)) : json());
    item.set("w_id_ticks", b.w_id ? exact(*b.w_id) : json());
    beacons.push(item);
  }
  out.set("beacons", beacons);
  return out;
}

family_file parse_family(const json& doc, std::string_view source) {
  const reader r(source);
  family_file f;
  if (!doc.is_object()) r.fail("document", "expected a JSON object");
  const std::string format = r.string(r.member(doc, "format", "file"), "format");
  if (format != family_file_format)
    r.fail("format", fmt::format("'{}' is not '{}'", format, family_file_format));
  f.version = static_cast<int>(r.integer(r.member(doc, "version", "file"), "version"));
  if (f.version < 1 || f.version > family_file_version)
    r.fail("version", fmt::format("{} is not supported (this tool reads 1..{})", f.version,
                                  family_file_version));
  if (const json* p = r.optional_object(doc, "provenance", "file")) {
    if (const json* v = r.optional_member(*p, "tool", "provenance"))
      f.provenance.tool = r.string(*v, "provenance.tool");
    if (const json* v = r.optional_member(*p, "tool_version", "provenance"))
      f.provenance.tool_version = r.string(*v, "provenance.tool_version");
    if (const json* v = r.optional_member(*p, "command_line", "provenance"))
      f.provenance.command_line = r.string(*v, "provenance.command_line");
    if (const json* v = r.optional_member(*p, "source", "provenance"))
      f.provenance.source = r.string(*v, "provenance.source");
  }
  const json& timing = r.member(doc, "timing", "file");
  const rational tick_us =
      r.exact_rational(r.member(timing, "tick_us", "timing"), "timing.tick_us");
  const long long t1 = r.integer(r.member(timing, "t1_ticks", "timing"), "timing.t1_ticks");
  const long long t0 = r.integer(r.member(timing, "t0_ticks", "timing"), "timing.t0_ticks");
  try {
    f.timing = timing_in_ticks(t1, t0, tick_us);
    // The file written from it gives t1_us and t0_us too (family_json): each must read back.
    for (const rational& us : {f.timing.t1_us(), f.timing.t0_us()})
      (void)parse_rational(to_string(us), "t1_ticks or t0_ticks times tick_us");
  } catch (const input_error& e) {
    r.fail("timing", e.what());
  }
  for (const char* key : {"t1_us", "t0_us"})
    if (const json* v = r.optional_member(timing, key, "timing")) {
      const rational us = r.exact_rational(*v, fmt::format("timing.{}", key));
      if (us != (key[1] == '1' ? f.timing.t1_us() : f.timing.t0_us()))
        r.fail(fmt::format("timing.{}", key), "contradicts the ticks times tick_us");
    }
  if (const json* l = r.optional_object(doc, "limits", "file")) {
    family_limits limits;
    auto opt = [&](const char* key) -> std::optional<rational> {
      if (const json* v = r.optional_member(*l, key, "limits")) {
        const std::string where = fmt::format("limits.{}", key);
        const rational us = r.exact_rational(*v, where);
        if (us < 0)
          r.fail(where, fmt::format("{} us is negative: durations are >= 0", to_string(us)));
        return us;
      }
      return std::nullopt;
    };
    limits.burst_min_us = opt("burst_min_us");
    limits.burst_max_us = opt("burst_max_us");
    limits.gap_min_us = opt("gap_min_us");
    limits.gap_max_us = opt("gap_max_us");
    // The ranges must not be inverted, and must leave room for one symbol: a burst lasts at
    // least a 1 symbol and a gap at least a 0 symbol.
    for (const auto& [name, min, max, symbol, symbol_name] :
         {std::tuple{"burst", limits.burst_min_us, limits.burst_max_us, f.timing.t1_us(), "1"},
          std::tuple{"gap", limits.gap_min_us, limits.gap_max_us, f.timing.t0_us(), "0"}}) {
      if (min && max && *min > *max)
        r.fail(fmt::format("limits.{}_min_us", name),
               fmt::format("{} us is above limits.{}_max_us {} us", to_string(*min), name,
                           to_string(*max)));
      if (max && *max < symbol)
        r.fail(fmt::format("limits.{}_max_us", name),
               fmt::format("{} us is below one {} symbol ({} us): no code can meet it",
                           to_string(*max), symbol_name, to_string(symbol)));
    }
    if (const json* v = r.optional_member(*l, "max_zero_run", "limits")) {
      const long long z = r.integer(*v, "limits.max_zero_run");
      if (z < 1 || z > 1000) r.fail("limits.max_zero_run", "expected 1..1000 or null");
      limits.max_zero_run = static_cast<int>(z);
    }
    f.limits = limits;
  }
  if (const json* w = r.optional_object(doc, "window", "file")) {
    f.window_from = r.exact_rational(r.member(*w, "from_ticks", "window"), "window.from_ticks");
    f.window_to = r.exact_rational(r.member(*w, "to_ticks", "window"), "window.to_ticks");
    if (*f.window_from <= 0)
      r.fail("window.from_ticks", fmt::format("{} is not > 0: a window has a positive width",
                                              to_string(*f.window_from)));
    if (*f.window_from > *f.window_to) r.fail("window", "from_ticks is above to_ticks");
  }
  // Scores are variances and windows widths: never negative.
  const auto non_negative = [&](const json& value, const std::string& where) {
    const rational v = r.exact_rational(value, where);
    if (v < 0) r.fail(where, fmt::format("{} is negative", to_string(v)));
    return v;
  };
  const auto non_negative_real = [&](const json& value, const std::string& where) {
    const exact_real v = r.exact_value(value, where);
    if (v.sign() < 0) r.fail(where, fmt::format("{} is negative", v.to_string()));
    return v;
  };
  if (const json* s = r.optional_object(doc, "scores", "file")) {
    if (const json* v = r.optional_member(*s, "worst", "scores"))
      f.worst = non_negative_real(*v, "scores.worst");
    if (const json* v = r.optional_member(*s, "mean", "scores"))
      f.mean = non_negative(*v, "scores.mean");
  }
  if (const json* v = r.optional_member(doc, "w_id_ticks", "file"))
    f.w_id = non_negative(*v, "w_id_ticks");
  if (const json* d = r.optional_object(doc, "design", "file")) {
    family_design& design = f.design;
    if (const json* t = r.optional_object(*d, "timing", "design")) {
      auto value = [&](const char* key) {
        const json* v = r.optional_member(*t, key, "design.timing");
        return v ? r.exact_rational(*v, fmt::format("design.timing.{}", key)) : rational(0);
      };
      try {
        design.timing = make_timing_model(value("tolerance_ticks") * f.timing.tick_us,
                                          value("tolerance_rel"),
                                          value("mark_excess_ticks") * f.timing.tick_us,
                                          f.timing.tick_us);
      } catch (const input_error& e) {
        r.fail("design.timing", e.what());
      }
    }
    if (const json* v = r.optional_member(*d, "identify_from_ticks", "design")) {
      design.identify_from = r.exact_rational(*v, "design.identify_from_ticks");
      if (*design.identify_from < 0) r.fail("design.identify_from_ticks", "must be >= 0");
    }
    if (const json* s = r.optional_object(*d, "turret_rps", "design")) {
      design.turret_rps_from = r.exact_rational(r.member(*s, "from", "design.turret_rps"),
                                                "design.turret_rps.from");
      design.turret_rps_to =
          r.exact_rational(r.member(*s, "to", "design.turret_rps"), "design.turret_rps.to");
      if (*design.turret_rps_from <= 0 || *design.turret_rps_from > *design.turret_rps_to)
        r.fail("design.turret_rps", "expected 0 < from <= to");
    }
    if (const json* v = r.optional_member(*d, "min_distance", "design")) {
      const long long m = r.integer(*v, "design.min_distance");
      if (m < 0 || m > 64) r.fail("design.min_distance", "expected 0..64");
      design.min_distance = static_cast<int>(m);
    }
    if (const json* v = r.optional_member(*d, "constant_weight", "design")) {
      if (!v->is_bool()) r.fail("design.constant_weight", "expected true or false");
      design.constant_weight = v->as_bool();
    }
    if (const json* l = r.optional_object(*d, "lengths", "design")) {
      const long long a = r.integer(r.member(*l, "from", "design.lengths"), "design.lengths.from");
      const long long b = r.integer(r.member(*l, "to", "design.lengths"), "design.lengths.to");
      if (a < 1 || b > 64 || a > b) r.fail("design.lengths", "expected 1 <= from <= to <= 64");
      design.length_from = static_cast<int>(a);
      design.length_to = static_cast<int>(b);
    }
  }
  if (const json* m = r.optional_object(doc, "margin", "file")) {
    timing_margin margin;
    if (const json* v = r.optional_member(*m, "tolerance_ticks", "margin"))
      margin.tolerance = non_negative(*v, "margin.tolerance_ticks");
    if (const json* v = r.optional_member(*m, "attained", "margin")) {
      if (!v->is_bool()) r.fail("margin.attained", "expected true or false");
      margin.attained = v->as_bool();
    }
    f.margin = margin;
  }

  const json& beacons = r.member(doc, "beacons", "file");
  if (!beacons.is_array() || beacons.size() == 0) r.fail("beacons", "expected a non-empty array");
  std::set<long long> ids;
  for (std::size_t k = 0; k < beacons.size(); ++k) {
    const std::string where = fmt::format("beacons[{}]", k);
    const json& item = beacons.at(k);
    family_beacon b;
    const long long id = r.integer(r.member(item, "id", where), where + ".id");
    if (id < 0 || id > 1'000'000) r.fail(where + ".id", "expected 0..1000000");
    if (!ids.insert(id).second) r.fail(where + ".id", fmt::format("{} appears twice", id));
    b.id = static_cast<int>(id);
    b.bits = r.string(r.member(item, "bits", where), where + ".bits");
    try {
      code::from_bits(b.bits, f.timing.t1, f.timing.t0);
    } catch (const input_error& e) {
      r.fail(where + ".bits", e.what());
    }
    if (const json* v = r.optional_member(item, "length", where))
      if (r.integer(*v, where + ".length") != static_cast<long long>(b.bits.size()))
        r.fail(where + ".length", "contradicts the bits");
    if (const json* v = r.optional_member(item, "mask", where))
      if (b.bits.size() <= 64 &&
          r.string(*v, where + ".mask") != fmt::format("0x{:X}", mask_of(b.bits)))
        r.fail(where + ".mask", "contradicts the bits");
    if (const json* v = r.optional_member(item, "period_ticks", where))
      if (r.integer(*v, where + ".period_ticks") !=
          code::from_bits(b.bits, f.timing.t1, f.timing.t0).period())
        r.fail(where + ".period_ticks", "contradicts the bits and the timing");
    if (const json* v = r.optional_member(item, "worst", where))
      b.worst = non_negative_real(*v, where + ".worst");
    if (const json* v = r.optional_member(item, "mean", where))
      b.mean = non_negative(*v, where + ".mean");
    if (const json* v = r.optional_member(item, "w_id_ticks", where))
      b.w_id = non_negative(*v, where + ".w_id_ticks");
    f.beacons.push_back(std::move(b));
  }
  return f;
}

family_file parse_family_text(std::string_view text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const input_error&) {
    throw;
  } catch (const std::exception& e) {
    throw input_error(fmt::format("invalid family file '{}': not JSON: {}", source, e.what()));
  }
  return parse_family(doc, source);
}

family_file read_family_file(const std::string& path, std::string_view what) {
  return parse_family_text(read_text_file(path, family_file_max_bytes, what), path);
}

// ---- the C header ---------------------------------------------------------------------------

}  // namespace beams
