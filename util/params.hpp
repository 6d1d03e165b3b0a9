#pragma once
// The suite's one typed parameter table. Every parameter a user can set (the environment's,
// each planner's, bench_all's top-level keys) is declared once as an entry: name, type, unit,
// range or choices, default and a one-line meaning, bound to the field of an options struct
// that holds its value (as OMPL's ParamSet binds a setter). The one validator (check), the one
// setter path (assign) and the printers (bench_all --list-planners, --help, docs/parameters.md)
// all read the same entries, so a parameter cannot be checked against one range and documented
// with another.
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace uavvlc {

enum class ParamType { number, integer, boolean, string };
std::string to_string(ParamType t);  // "number", "integer", "boolean", "string"

/// The allowed interval of a number or an integer; ends are inclusive unless open.
struct ParamBounds {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;
};

/// One declared parameter, as it is validated, listed and documented.
struct ParamInfo {
  std::string name;
  ParamType type = ParamType::number;
  ParamBounds bounds;                // number, integer
  std::vector<std::string> choices;  // string: the allowed values (empty: any string)
  nlohmann::json default_value;      // the bound field's value at declaration
  std::string unit;                  // empty: none
  std::string meaning;               // one line
};

/// "[0, 1000]" (integers as integers), "(0.0, 90.0)", "true or false", "a, b", "any string".
std::string allowed_text(const ParamInfo& p);
/// The phrase of an error message: "an integer in [1, 1000]", "a number in (0.0, 90.0)".
std::string range_text(const ParamInfo& p);
/// Throws InputError naming `key` unless `v` has p's type and lies in its range or choices.
void check_value(const ParamInfo& p, const nlohmann::json& v, const std::string& key);
/// {"name", "type", "unit", "default", "meaning"} and "range" [lo, hi] (with "lo_open" /
/// "hi_open" when open) or "choices": the machine-readable listing.
void to_json(nlohmann::json& j, const ParamInfo& p);

/// The known key a mistyped `asked` most likely meant: the one that ends with "." + asked
/// (a missing prefix such as "planners."), else the closest by edit distance when close enough.
std::optional<std::string> suggest_key(const std::string& asked, const std::vector<std::string>& known);

/// An ordered set of declared parameters, each bound to a field (or any setter).
class ParamTable {
 public:
  using Setter = std::function<void(const nlohmann::json&)>;
  using Getter = std::function<nlohmann::json()>;

  // The field's current value is the default; the field's type is the parameter's type.
  void add(std::string name, double& field, ParamBounds b, std::string meaning, std::string unit = "");
  void add(std::string name, int& field, ParamBounds b, std::string meaning, std::string unit = "");
  void add(std::string name, long& field, ParamBounds b, std::string meaning, std::string unit = "");
  void add(std::string name, bool& field, std::string meaning);
  void add(std::string name, std::string& field, std::vector<std::string> choices, std::string meaning);
  // An enum field declared as a string choice: {{"name", Enum::value}, ...}.
  template <class E>
    requires std::is_enum_v<E>
  void add(std::string name, E& field, std::vector<std::pair<std::string, E>> choices, std::string meaning) {
    ParamInfo info{std::move(name), ParamType::string, {}, {}, nullptr, "", std::move(meaning)};
    for (const auto& [text, value] : choices) {
      info.choices.push_back(text);
      if (value == field) info.default_value = text;
    }
    add(std::move(info),
        [&field, choices](const nlohmann::json& v) {
          for (const auto& [text, value] : choices)
            if (v.get<std::string>() == text) field = value;
        },
        [&field, choices]() -> nlohmann::json {
          for (const auto& [text, value] : choices)
            if (value == field) return text;
          return nullptr;
        });
  }
  // Any other binding: `set` receives a value already checked against `info`.
  void add(ParamInfo info, Setter set, Getter get);

  const std::vector<ParamInfo>& infos() const { return infos_; }
  const ParamInfo* find(const std::string& name) const;
  std::vector<std::string> names() const;

  // Throws InputError unless `patch` is an object whose every key is declared, with a value of
  // its type in its range. Keys are named "<where>.<key>"; an unknown key's message says
  // "is not <unknown_phrase>", lists the known keys and suggests the closest.
  void check(const nlohmann::json& patch, const std::string& where,
             const std::string& unknown_phrase = "a known parameter") const;
  // check, then writes the values of `patch` into their fields; the others keep theirs.
  void assign(const nlohmann::json& patch, const std::string& where,
              const std::string& unknown_phrase = "a known parameter") const;
  // check, then writes every field: its value in `patch`, or its default.
  void reset(const nlohmann::json& patch, const std::string& where,
             const std::string& unknown_phrase = "a known parameter") const;
  // Every parameter with the value its field holds now.
  nlohmann::json values() const;
  // Every parameter with its default.
  nlohmann::json defaults() const;

 private:
  std::vector<ParamInfo> infos_;
  std::vector<Setter> setters_;
  std::vector<Getter> getters_;
};

}  // namespace uavvlc
