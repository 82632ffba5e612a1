// Error messages that name parameters by key, so that each front end can spell them its way.
#include "beams/error.hpp"

#include <algorithm>

namespace beams {

namespace {

constexpr char open_mark = '\x1e', close_mark = '\x1f';

bool is_key(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

/// Calls literal(text) and key(name) over the pieces of a marked message, in order. A
/// marker pair around something that is not a key (user text holding the bytes) stays text.
template <class Literal, class Key>
void for_each_piece(std::string_view text, Literal&& literal, Key&& key) {
  while (!text.empty()) {
    const std::size_t open = text.find(open_mark);
    const std::size_t close = open == std::string_view::npos ? open : text.find(close_mark, open);
    if (close == std::string_view::npos || !is_key(text.substr(open + 1, close - open - 1))) {
      literal(text);
      return;
    }
    literal(text.substr(0, open));
    key(text.substr(open + 1, close - open - 1));
    text.remove_prefix(close + 1);
  }
}

}  // namespace

std::string with_parameter_names(std::string_view text,
                                 const std::function<std::string(std::string_view)>& name) {
  std::string out;
  for_each_piece(
      text, [&](std::string_view piece) { out += piece; },
      [&](std::string_view key) { out += name(key); });
  return out;
}

std::string param(std::string_view key) {
  return std::string(1, open_mark) + std::string(key) + close_mark;
}

input_error::input_error(const std::string& message)
    : std::runtime_error(
          with_parameter_names(message, [](std::string_view key) { return std::string(key); })),
      template_(message) {
  for_each_piece(
      template_, [](std::string_view) {},
      [&](std::string_view key) {
        if (std::find(parameters_.begin(), parameters_.end(), key) == parameters_.end())
          parameters_.emplace_back(key);
      });
}

std::string input_error::message(
    const std::function<std::string(std::string_view key)>& name) const {
  return with_parameter_names(template_, name);
}

}  // namespace beams
