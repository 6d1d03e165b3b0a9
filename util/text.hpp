#pragma once
// Small text parsers shared by the command line, the config files and planner parameters.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "util/errors.hpp"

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

/// `s` without leading and trailing blanks (spaces, tabs, carriage returns).
inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

/// The whitespace-separated words of `text`.
inline std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// Hidden-layer widths "64,64": 1 to 8 integers in [1, 4096]; InputError naming `field` otherwise.
inline std::vector<int> parse_layer_widths(const std::string& text, const std::string& field) {
  std::vector<int> out;
  for (const auto& item : split_list(text, ',')) {
    const auto v = parse_finite(item);
    if (!v || *v != std::floor(*v) || *v < 1 || *v > 4096)
      throw InputError(field + " = \"" + text + "\": must be comma-separated layer widths in [1, 4096], e.g. 64,64");
    out.push_back(static_cast<int>(*v));
  }
  if (out.empty() || out.size() > 8) throw InputError(field + " = \"" + text + "\": 1 to 8 hidden layers");
  return out;
}

}  // namespace uavvlc
