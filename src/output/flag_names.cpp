// The library names parameters by key (beams::param); the command line names them by flag.
#include "output/flag_names.hpp"

#include <vector>

namespace beams::output {

namespace {
std::vector<std::pair<std::string, std::string>>& spellings() {
  static std::vector<std::pair<std::string, std::string>> names;
  return names;
}
}  // namespace

std::string flag_name(std::string_view key) {
  for (const auto& [k, flag] : spellings())
    if (k == key) return flag;
  std::string flag = "--";
  for (char ch : key) flag += ch == '_' ? '-' : ch;
  return flag;
}

void spell_parameters(std::initializer_list<std::pair<std::string_view, std::string_view>> names) {
  spellings().clear();
  for (auto [key, flag] : names) spellings().emplace_back(key, flag);
}

std::string error_text(const input_error& e) {
  return e.message(flag_name);
}

std::string with_flags(std::string_view text) {
  return with_parameter_names(text, flag_name);
}

}  // namespace beams::output
