// The candidate codes (the necklaces the receiver limits allow): their count and their listing.
#pragma once

#include <cstdint>
#include <string>

#include "beams/json.hpp"
#include "beams/search/candidates.hpp"

namespace beams::output {

/// The count as JSON: `length`, `limits` (output/search_output's limits_json) and `count`.
json candidates_count_json(int length, const search::receiver_limits& limits,
                           const search::run_limits& runs, std::uint64_t count);
/// The count as CSV: "length,count" and one row.
std::string candidates_count_csv(int length, std::uint64_t count);
/// The count as text: the number on one line.
std::string candidates_count_text(std::uint64_t count);

/// A listing written while the candidates are enumerated (at 64 bits there are far too many
/// to hold): head(), then append_row() for each candidate in order, then tail(); together they
/// are one document. Text: one bit string a line. JSON: the count object with `codes`, a list
/// of bit strings. CSV: `bits,mask,weight` with the mask in hexadecimal.
class candidate_listing {
 public:
  enum class format { text, json, csv };
  candidate_listing(format kind, int length, const search::receiver_limits& limits,
                    const search::run_limits& runs, std::uint64_t count);

  std::string head() const;
  /// Appends the row of the candidate `bits` to `out`.
  void append_row(std::string& out, std::uint64_t bits);
  std::string tail() const;

 private:
  format kind_;
  int length_;
  json count_;  ///< candidates_count_json, the head of a JSON listing
  bool first_ = true;
};

}  // namespace beams::output
