// The code model: parsing bit strings and report codes into cyclic runs.
#include "beams/code.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "beams/error.hpp"

namespace beams {

ticks checked_symbol_ticks(long long value, std::string_view what) {
  if (value < 1 || value > max_symbol_ticks)
    throw input_error(
        fmt::format("invalid {} '{}': a symbol lasts 1..{} ticks", what, value, max_symbol_ticks));
  return value;
}

code code::from_bits(std::string_view bits, ticks t1, ticks t0) {
  if (bits.empty()) throw input_error("invalid code '': empty bit string");
  if (auto bad = bits.find_first_not_of("01"); bad != std::string_view::npos)
    throw input_error(
        fmt::format("invalid code '{}': character '{}' is not 0 or 1", bits, bits[bad]));
  if (bits.find('1') == std::string_view::npos)
    throw input_error(fmt::format("invalid code '{}': no 1, the beacon is never seen", bits));
  checked_symbol_ticks(t1, "t1");
  checked_symbol_ticks(t0, "t0");
  if (bits.size() > static_cast<std::size_t>(max_period_ticks / std::max(t1, t0)))
    throw input_error(
        fmt::format("invalid code '{}': period exceeds {} ticks", bits, max_period_ticks));
  std::vector<run> runs;
  for (char c : bits) runs.push_back({c == '1', c == '1' ? t1 : t0});
  code result = from_runs(std::move(runs), 0);
  result.bits_ = std::string(bits);
  result.t1_ = t1;
  result.t0_ = t0;
  return result;
}

code code::from_runs(std::vector<run> runs, ticks origin) {
  if (runs.empty()) throw input_error("invalid code: no runs");
  ticks period = 0;
  for (const run& r : runs) {
    if (r.duration < 1 || r.duration > max_period_ticks)
      throw input_error(fmt::format("invalid code: run duration {} ticks", r.duration));
    period += r.duration;  // both <= max_period_ticks = 10^8 here: no overflow
    if (period > max_period_ticks)
      throw input_error(fmt::format("invalid code: period exceeds {} ticks", max_period_ticks));
  }
  if (std::none_of(runs.begin(), runs.end(), [](const run& r) { return r.on; }))
    throw input_error("invalid code: no ON run, the beacon is never seen");
  // Merge equal neighbours, then the last run into the first when they match cyclically.
  std::vector<run> merged;
  for (const run& r : runs) {
    if (!merged.empty() && merged.back().on == r.on)
      merged.back().duration += r.duration;
    else
      merged.push_back(r);
  }
  // Any int64 origin: reduce it first, so origin - duration below cannot overflow.
  origin %= period;
  if (merged.size() > 1 && merged.front().on == merged.back().on) {
    origin -= merged.back().duration;
    merged.front().duration += merged.back().duration;
    merged.pop_back();
  }
  code result;
  result.runs_ = std::move(merged);
  result.period_ = period;
  result.origin_ = ((origin % period) + period) % period;
  result.finish();
  return result;
}

void code::finish() {
  gaps_.clear();
  longest_gap_ = 0;
  ticks t = origin_;  // origin + period < 2 * 10^8 below
  for (const run& r : runs_) {
    if (!r.on) {
      gaps_.push_back({t % period_, r.duration});
      longest_gap_ = std::max(longest_gap_, r.duration);
    }
    t += r.duration;
  }
  const std::size_t n = runs_.size();
  for (primitive_runs_ = 1; primitive_runs_ < n; ++primitive_runs_) {
    if (n % primitive_runs_ != 0) continue;
    bool repeats = true;
    for (std::size_t k = 0; k + primitive_runs_ < n && repeats; ++k)
      repeats = runs_[k] == runs_[k + primitive_runs_];
    if (repeats) break;
  }
}

code code::paper(int i, int nc, ticks t1, ticks t0) {
  if (nc < 1 || nc > 1000)
    throw input_error(fmt::format("invalid report family size NC={}: expected 1..1000", nc));
  if (i < 1 || i > nc)
    throw input_error(
        fmt::format("invalid report code index {} for NC={}: expected 1..{}", i, nc, nc));
  std::string bits = std::string(i, '1') + "0" + std::string(2 * nc - i, '1') + "0";
  return from_bits(bits, t1, t0);
}

code code::parse(std::string_view spec, ticks t1, ticks t0) {
  constexpr std::string_view prefix = "paper:";
  if (!spec.starts_with(prefix)) return from_bits(spec, t1, t0);
  std::string_view rest = spec.substr(prefix.size());
  auto read_int = [&](std::string_view text) {
    int value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
      throw input_error(fmt::format("invalid code '{}': expected paper:I or paper:I/NC", spec));
    return value;
  };
  auto slash = rest.find('/');
  int i = read_int(rest.substr(0, slash));
  int nc = slash == std::string_view::npos ? 5 : read_int(rest.substr(slash + 1));
  return paper(i, nc, t1, t0);
}

std::string code::label() const {
  if (!bits_.empty()) {
    if (t1_ == 1 && t0_ == 1) return bits_;
    return fmt::format("{} (t1={}, t0={})", bits_, t1_, t0_);
  }
  std::string out;
  for (const run& r : runs_)
    out += fmt::format("{}{}{}", out.empty() ? "" : " ", r.on ? "ON" : "OFF", r.duration);
  return out;
}

bool code::on_at(ticks t) const {
  // t % P and origin are in (-P, P): their difference cannot overflow for any int64 t.
  ticks phase = (((t % period_ - origin_) % period_) + period_) % period_;
  for (const run& r : runs_) {
    if (phase < r.duration) return r.on;
    phase -= r.duration;
  }
  return false;  // unreachable: phase < period
}

}  // namespace beams
