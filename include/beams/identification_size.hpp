// How much work an identification analysis is, known before it runs (docs/design.md section 6).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "beams/code.hpp"
#include "beams/rational.hpp"

namespace beams {

/// An estimate, in piece evaluations, of the work of analyze_identification(family, i, W) at
/// one window W = `to` (`from` nullopt), or of compute_identification_curve on [from, to]:
/// phase pieces (edges and burst thresholds) times the bursts a window shows times the
/// family's bursts (the decoding of each piece), times the W-pieces (five analyses each) of
/// a curve. Not exact (within about 5x of the time measured on small families): for refusing
/// a request that would run for hours before it starts. Cheap: O(bursts of the family).
/// REQUIRES: i < family.size(), 0 <= from <= to.
double identification_work(const std::vector<code>& family, std::size_t i,
                           const std::optional<rational>& from, const rational& to);
/// The most piece evaluations one identify or plot identify takes (a few seconds' work).
inline constexpr double max_identification_work = 2e8;
/// The most codes identify and plot identify take (their output has a row per pair).
inline constexpr std::size_t max_identification_codes = 256;
/// The most bursts the codes of one family may have together (W_id is quadratic in them).
inline constexpr std::size_t max_identification_bursts = 8192;

}  // namespace beams
