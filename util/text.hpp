#pragma once
// Small text parsers shared by the command line, the config files and planner parameters.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace uavvlc {

/// Splits `text` at every `sep`; a trailing separator yields a last empty item, "" yields none.
inline std::vector<std::string> split_list(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(text);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!text.empty() && text.back() == sep) out.push_back("");
  return out;
}

/// The finite number `s` spells in full (std::stod syntax), or nothing.
inline std::optional<double> parse_finite(const std::string& s) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (...) {
    return std::nullopt;
  }
  if (s.empty() || used != s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace uavvlc
