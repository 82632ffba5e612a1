// The candidate codes (the necklaces the receiver limits allow): their count and their listing.
#include "output/candidates_output.hpp"

#include <fmt/format.h>

#include "output/search_output.hpp"

namespace beams::output {

json candidates_count_json(int length, const search::receiver_limits& limits,
                           const search::run_limits& runs, std::uint64_t count) {
  return json::make_object()
      .set("length", length)
      .set("limits", limits_json(limits, runs))
      .set("count", count);
}

std::string candidates_count_csv(int length, std::uint64_t count) {
  return fmt::format("length,count\n{},{}\n", length, count);
}

std::string candidates_count_text(std::uint64_t count) {
  return fmt::format("{}\n", count);
}

candidate_listing::candidate_listing(format kind, int length,
                                     const search::receiver_limits& limits,
                                     const search::run_limits& runs, std::uint64_t count)
    : kind_(kind), length_(length), count_(candidates_count_json(length, limits, runs, count)) {}

std::string candidate_listing::head() const {
  switch (kind_) {
    case format::json: {
      std::string text = count_.dump(-1);
      text.pop_back();  // reopen the object to stream the codes
      return text + ",\"codes\":[";
    }
    case format::csv:
      return "bits,mask,weight\n";
    case format::text:
      break;
  }
  return "";
}

void candidate_listing::append_row(std::string& out, std::uint64_t bits) {
  const std::string text = search::to_bits(bits, length_);
  switch (kind_) {
    case format::json:
      out += fmt::format("{}\n\"{}\"", first_ ? "" : ",", text);
      break;
    case format::csv:
      out += fmt::format("{},0x{:X},{}\n", text, bits, search::weight(bits));
      break;
    case format::text:
      out += text + "\n";
      break;
  }
  first_ = false;
}

std::string candidate_listing::tail() const {
  return kind_ == format::json ? "]}\n" : "";
}

}  // namespace beams::output
