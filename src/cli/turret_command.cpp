// beams-design turret: rank turret periods by the worst excess of the variance over the bound.
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

#include "beams/analysis.hpp"
#include "beams/error.hpp"
#include "beams/turret.hpp"
#include "cli/commands.hpp"
#include "cli/search_options.hpp"

namespace beams::cli {

namespace {

/// A progress line on stderr, only when stderr is a terminal and the run has lasted a while.
class progress_line {
 public:
  progress_line()
      : enabled_(isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  ~progress_line() {
    if (shown_) std::fprintf(stderr, "\r%60s\r", "");
  }
  void update(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(200))
      return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\rturret: %3.0f%% (%zu of %zu blocks of windows)", 100.0 * done / total,
                 done, total);
    std::fflush(stderr);
  }

 private:
  bool enabled_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_{};
  std::mutex mutex_;
};

/// Splits list options given as several tokens and/or comma-separated.
std::vector<std::string> split_list(const std::vector<std::string>& tokens) {
  std::vector<std::string> items;
  for (const std::string& token : tokens) {
    std::stringstream stream(token);
    std::string item;
    while (std::getline(stream, item, ','))
      if (!item.empty()) items.push_back(item);
  }
  return items;
}

ticks parse_ticks(const std::string& text, std::string_view what) {
  rational value = parse_rational(text, what);
  if (denominator(value) != 1 || value < 1 ||
      value > rational(std::numeric_limits<ticks>::max() / 2))
    throw input_error(
        fmt::format("invalid {} '{}': expected a whole number of ticks >= 1", what, text));
  return static_cast<ticks>(numerator(value));
}

std::string percent(const rational& excess) {
  return fmt::format("{:+.3f}%", 100 * to_double(excess));
}

json class_json(const turret_options& o, const lattice_worst& w) {
  json out = json::make_object();
  out.set("code", o.codes[w.code_index].label()).set("code_index", w.code_index);
  out.set("gcd", w.gcd).set("turns", w.turns).set("detected", w.detected);
  if (!w.detected) return out;
  out.set("value", exact_json(w.value)).set("value_approx", to_double(w.value));
  out.set("excess", exact_json(w.excess)).set("excess_approx", to_double(w.excess));
  out.set("window", exact_json(w.window)).set("offset", w.offset);
  out.set("worst_bias", exact_json(w.worst_bias)).set("worst_bias_approx", to_double(w.worst_bias));
  return out;
}

std::string output_json(const turret_options& o, const turret_ranking& r, std::size_t top) {
  json out = json::make_object();
  json codes = json::make_array();
  for (std::size_t ci = 0; ci < o.codes.size(); ++ci) {
    const code& c = o.codes[ci];
    codes.push(json::make_object()
                   .set("code", c.label())
                   .set("bits", c.bits())
                   .set("period", c.period())
                   .set("longest_gap", c.longest_gap())
                   .set("bound", exact_json(variance_bound(c)))
                   .set("windows", r.windows[ci].size())
                   .set("window_from", exact_json(r.windows[ci].front()))
                   .set("window_to", exact_json(r.windows[ci].back())));
  }
  out.set("codes", codes).set("metric", to_string(r.metric));
  out.set("threshold", exact_json(r.threshold)).set("threshold_approx", to_double(r.threshold));
  out.set("periods", r.periods.size())
      .set("passing", r.passing)
      .set("distinct_work", r.classes.size());
  json classes = json::make_array();
  for (const lattice_worst& w : r.classes) classes.push(class_json(o, w));
  out.set("classes", classes);
  json groups = json::make_array();
  for (const turret_group& g : r.groups) {
    json gcds = json::make_array();
    for (std::size_t k : g.classes) gcds.push(r.classes[k].gcd);
    groups.push(json::make_object()
                    .set("gcds", gcds)
                    .set("periods", g.periods)
                    .set("first_period", g.first_period)
                    .set("excess", exact_json(g.excess))
                    .set("excess_approx", to_double(g.excess))
                    .set("worst", class_json(o, r.classes[g.worst_class]))
                    .set("worst_bias", exact_json(g.worst_bias))
                    .set("passes", g.passes));
  }
  out.set("groups", groups);
  json ranked = json::make_array();
  for (std::size_t k = 0; k < std::min(top, r.periods.size()); ++k) {
    const turret_period_result& p = r.periods[k];
    const lattice_worst& w = r.classes[p.worst_class];
    ranked.push(json::make_object()
                    .set("rank", p.rank)
                    .set("turret_period", p.turret_period)
                    .set("excess", exact_json(p.excess))
                    .set("excess_approx", to_double(p.excess))
                    .set("passes", p.passes)
                    .set("code", o.codes[w.code_index].label())
                    .set("gcd", w.gcd)
                    .set("window", exact_json(w.window))
                    .set("offset", w.offset));
  }
  out.set("top", ranked);
  json passing = json::make_array();
  for (const turret_period_result& p : r.periods)
    if (p.passes) passing.push(p.turret_period);
  out.set("passing_periods", passing);
  return out.dump() + "\n";
}

/// A code in a CSV cell: its bits (the label can hold a comma), or its runs.
std::string csv_name(const code& c) {
  return c.bits().empty() ? c.label() : c.bits();
}

std::string output_csv(const turret_options& o, const turret_ranking& r) {
  std::string out =
      "rank,turret_period,excess,excess_approx,passes,code,gcd,turns,window,offset,value\n";
  for (const turret_period_result& p : r.periods) {
    const lattice_worst& w = r.classes[p.worst_class];
    out += fmt::format(
        "{},{},{},{:.9g},{},{},{},{},{},{},{}\n", p.rank, p.turret_period, to_string(p.excess),
        to_double(p.excess), p.passes ? 1 : 0, csv_name(o.codes[w.code_index]), w.gcd, w.turns,
        w.detected ? to_string(w.window) : "", w.offset, w.detected ? to_string(w.value) : "");
  }
  return out;
}

std::string output_text(const turret_options& o, const turret_ranking& r, std::size_t top) {
  std::string out;
  bool one_period = true;
  for (const code& c : o.codes) one_period = one_period && c.period() == o.codes.front().period();
  out += fmt::format("codes      {}\n", o.codes.size());
  for (std::size_t ci = 0; ci < o.codes.size(); ++ci) {
    const code& c = o.codes[ci];
    out += fmt::format(
        "  [{}] {}  period {}, longest gap {}, bound {}; W = {} .. {} ({} windows)\n", ci,
        c.label(), c.period(), c.longest_gap(), exact_text(variance_bound(c)),
        to_string(r.windows[ci].front()), to_string(r.windows[ci].back()), r.windows[ci].size());
  }
  auto [lowest, highest] = std::minmax_element(o.turret_periods.begin(), o.turret_periods.end());
  out += fmt::format(
      "periods    {} turret periods, {} .. {}; every start offset; full cycles of P/gcd(P, T) "
      "turns\n",
      r.periods.size(), *lowest, *highest);
  out += fmt::format(
      "metric     {} (excess = worst {} / bound - 1, over codes, windows and offsets)\n",
      to_string(r.metric), r.metric == turret_metric::variance ? "variance" : "E[e^2]");
  out += fmt::format(
      "work       the result depends on T only through gcd(P, T): {} groups, {} code x class "
      "computations\n",
      r.groups.size(), r.classes.size());
  out += fmt::format("threshold  excess < {} ({}): {} of {} periods pass\n\n",
                     to_string(r.threshold), percent(r.threshold), r.passing, r.periods.size());

  out += fmt::format("{:>14} {:>7} {:>8} {:>11} {:>5} {:>9} {:>6} {:>10}  {}\n",
                     one_period ? "gcd(P, T)" : "gcds", "turns", "periods", "excess", "code", "W",
                     "offset", "max |bias|", "pass");
  for (const turret_group& g : r.groups) {
    const lattice_worst& w = r.classes[g.worst_class];
    std::string gcds;
    if (one_period) {
      gcds = std::to_string(r.classes[g.classes.front()].gcd);
    } else {
      for (std::size_t k : g.classes)
        gcds += (gcds.empty() ? "" : ",") + std::to_string(r.classes[k].gcd);
    }
    out += fmt::format("{:>14} {:>7} {:>8} {:>11} {:>5} {:>9} {:>6} {:>10.4g}  {}\n", gcds,
                       one_period ? std::to_string(w.turns) : "-", g.periods,
                       w.detected ? percent(g.excess) : "none", w.code_index,
                       w.detected ? to_string(w.window) : "-", w.offset, to_double(g.worst_bias),
                       g.passes ? "yes" : "no");
  }
  if (r.metric == turret_metric::variance) {
    out +=
        "note: a short cycle (few turns) can have a small variance and a systematic bias; see max "
        "|bias|, "
        "or rank with --metric mse\n";
    for (const turret_group& g : r.groups)
      if (g.passes && r.classes[g.worst_class].turns == 1) {
        out +=
            "note: with gcd(P, T) = P every turn sees the same phase: variance 0, but a constant "
            "error "
            "(the max |bias| column)\n";
        break;
      }
  }

  out += fmt::format("\n{:>5} {:>12} {:>11} {:>6} {:>5}  {}\n", "rank", "T", "excess", "gcd",
                     "code", "pass");
  for (std::size_t k = 0; k < std::min(top, r.periods.size()); ++k) {
    const turret_period_result& p = r.periods[k];
    const lattice_worst& w = r.classes[p.worst_class];
    out += fmt::format("{:>5} {:>12} {:>11} {:>6} {:>5}  {}\n", p.rank, p.turret_period,
                       w.detected ? percent(p.excess) : "none", w.gcd, w.code_index,
                       p.passes ? "yes" : "no");
  }
  return out;
}

}  // namespace

int run_turret(arguments args) {
  po::options_description options("turret options");
  options.add_options()(
      "codes", po::value<std::vector<std::string>>()->multitoken(),
      "codes: bits or paper:I, space or comma separated (default the report's paper:1..paper:5)")(
      "t1", po::value<long long>()->default_value(308),
      "duration of a 1 symbol, ticks (BeAMS: 308)")("t0",
                                                    po::value<long long>()->default_value(308),
                                                    "duration of a 0 symbol, ticks (BeAMS: 308)")(
      "period-from", po::value<std::string>(), "first turret period T, ticks")(
      "period-to", po::value<std::string>(), "last turret period T, ticks")(
      "periods", po::value<std::vector<std::string>>()->multitoken(),
      "turret periods, a list (instead of a range)")(
      "window-from", po::value<std::string>(),
      "first window W (default per code: its longest gap G)")(
      "window-to", po::value<std::string>(), "last window W (default per code: G + P)")(
      "window-step", po::value<std::string>(), "window step (default 1)")(
      "threshold", po::value<std::string>()->default_value("0.05"),
      "a period passes when its excess is below this")(
      "metric", po::value<std::string>()->default_value("variance"), "variance|mse")(
      "top", po::value<long long>()->default_value(10),
      "how many ranked periods to show (text, json)")(
      "threads", po::value<long long>()->default_value(0), "worker threads (0: all cores)")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv");
  po::variables_map values;
  if (!parse("turret", "(--period-from A --period-to B | --periods T...) [--codes C...] [options]",
             options, args, values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const ticks t1 = checked_symbol_ticks(values["t1"].as<long long>(), "--t1");
  const ticks t0 = checked_symbol_ticks(values["t0"].as<long long>(), "--t0");

  turret_options o;
  std::vector<std::string> specs =
      values.count("codes")
          ? split_list(values["codes"].as<std::vector<std::string>>())
          : std::vector<std::string>{"paper:1", "paper:2", "paper:3", "paper:4", "paper:5"};
  if (specs.empty()) throw input_error("invalid --codes: empty list");
  for (const std::string& s : specs) o.codes.push_back(code::parse(s, t1, t0));

  bool has_range = values.count("period-from") || values.count("period-to");
  if (has_range && values.count("periods"))
    throw input_error("give either --period-from/--period-to or --periods");
  if (values.count("periods")) {
    for (const std::string& s : split_list(values["periods"].as<std::vector<std::string>>()))
      o.turret_periods.push_back(parse_ticks(s, "--periods"));
  } else if (values.count("period-from") && values.count("period-to")) {
    ticks from = parse_ticks(values["period-from"].as<std::string>(), "--period-from");
    ticks to = parse_ticks(values["period-to"].as<std::string>(), "--period-to");
    if (to < from)
      throw input_error(fmt::format("invalid --period-to '{}': below --period-from {}", to, from));
    if (to - from >= max_turret_periods)
      throw input_error(fmt::format("invalid period range {}..{}: more than {} periods", from, to,
                                    max_turret_periods));
    for (ticks t = from; t <= to; ++t) o.turret_periods.push_back(t);
  } else {
    throw input_error("turret needs --period-from A --period-to B, or --periods T...");
  }

  if (values.count("window-from") || values.count("window-to") || values.count("window-step")) {
    if (!values.count("window-from") || !values.count("window-to"))
      throw input_error("a window range needs both --window-from and --window-to");
    o.windows =
        window_sweep{rational_option(values, "window-from"), rational_option(values, "window-to"),
                     optional_rational(values, "window-step").value_or(rational(1))};
  }
  o.threshold = rational_option(values, "threshold");
  const std::string metric = values["metric"].as<std::string>();
  if (metric == "variance")
    o.metric = turret_metric::variance;
  else if (metric == "mse")
    o.metric = turret_metric::mean_square;
  else
    throw input_error(fmt::format("invalid --metric '{}': expected variance|mse", metric));
  const long long top = values["top"].as<long long>();
  if (top < 0) throw input_error(fmt::format("invalid --top '{}': must be >= 0", top));
  const int threads = threads_option(values["threads"].as<long long>());

  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
  turret_ranking ranking;
  {
    progress_line progress;
    o.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };
    ranking = rank_turret_periods(o);
  }
  switch (format) {
    case output_format::json:
      print(output_json(o, ranking, static_cast<std::size_t>(top)));
      break;
    case output_format::csv:
      print(output_csv(o, ranking));
      break;
    default:
      print(output_text(o, ranking, static_cast<std::size_t>(top)));
  }
  return 0;
}

}  // namespace beams::cli
