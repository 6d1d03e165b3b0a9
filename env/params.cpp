#include "env/params.hpp"

#include <cmath>
#include <sstream>
#include <variant>

#include "util/errors.hpp"

namespace uavvlc {
namespace {

struct Field {
  const char* key;
  const char* unit;
  std::variant<double EnvParams::*, int EnvParams::*> member;
  double lo, hi;
  bool lo_open, hi_open;
  const char* meaning;
};

// The single table of parameters: JSON keys, units, ranges and meanings.
const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      {"K_up", "GUs/slot", &EnvParams::K_up, 1, 1000, false, false, "max GUs served in one slot, Eq. (5a)"},
      {"Phi_half_deg", "deg", &EnvParams::Phi_half_deg, 0, 90, true, true, "LED semi-angle at half power Phi_1/2"},
      {"Psi_c_deg", "deg", &EnvParams::Psi_c_deg, 0, 90, true, true, "receiver FOV half-angle Psi_c"},
      {"P_W", "W", &EnvParams::P_W, 0, 1e6, true, false, "GU transmit power P"},
      {"sigma_w2_dBm", "dBm", &EnvParams::sigma_w2_dBm, -300, 100, false, false, "noise power sigma_w^2"},
      {"xi", "1", &EnvParams::xi, 0, 1e3, true, false, "illumination response factor xi"},
      {"d_max_m", "m", &EnvParams::d_max_m, 0, 1e4, true, false, "max flight distance per slot d_max, Eq. (5c)"},
      {"C_th_bps_hz", "bit/s/Hz", &EnvParams::C_th_bps_hz, 0, 100, true, false, "capacity threshold C_th"},
      {"D_m", "m", &EnvParams::D_m, 0, 1e6, true, false, "side of the D x D area"},
      {"n_r", "1", &EnvParams::n_r, 1, 5, false, false, "concentrator refractive index n_r"},
      {"A_cm2", "cm^2", &EnvParams::A_cm2, 0, 1e4, true, false, "photodiode detector area A"},
      {"h_min_m", "m", &EnvParams::h_min_m, 0, 1e4, true, false, "minimum safe altitude h_min"},
      {"start_x_m", "m", &EnvParams::start_x_m, 0, 1e6, false, false, "start x (within [0, D])"},
      {"start_y_m", "m", &EnvParams::start_y_m, 0, 1e6, false, false, "start y (within [0, D])"},
  };
  return f;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

std::string range_text(const Field& f) {
  const bool is_int = std::holds_alternative<int EnvParams::*>(f.member);
  return std::string(is_int ? "an integer " : "a number ") + (f.lo_open ? "(" : "[") + fmt(f.lo) + ", " +
         fmt(f.hi) + (f.hi_open ? ")" : "]");
}

double get_value(const EnvParams& p, const Field& f) {
  return std::visit([&](auto m) { return static_cast<double>(p.*m); }, f.member);
}

void check_range(const Field& f, double v, const std::string& where) {
  const bool ok = std::isfinite(v) && (f.lo_open ? v > f.lo : v >= f.lo) && (f.hi_open ? v < f.hi : v <= f.hi);
  if (!ok)
    throw InputError(where + "." + f.key + " = " + fmt(v) + " is out of range: must be " + range_text(f) + " (" +
                     f.unit + ")");
}

}  // namespace

std::vector<std::string> preset_names() { return {"paper-calibrated", "paper-literal"}; }

EnvParams preset(const std::string& name) {
  EnvParams p;  // defaults are paper-calibrated
  if (name == "paper-calibrated") return p;
  if (name == "paper-literal") {
    p.C_th_bps_hz = 10.0;  // as printed in Sec. IV: infeasible at h >= h_min (docs/paper.md)
    return p;
  }
  throw InputError("preset = \"" + name + "\" is unknown: must be one of paper-calibrated, paper-literal");
}

void validate(const EnvParams& p) {
  for (const auto& f : fields()) check_range(f, get_value(p, f), "env");
  if (p.D_m / p.d_max_m > 1e6)
    throw InputError("env.D_m / env.d_max_m = " + fmt(p.D_m / p.d_max_m) +
                     " is out of range: must be <= 1e6 (slots needed to cross the area)");
  if (p.start_x_m > p.D_m || p.start_y_m > p.D_m)
    throw InputError("env.start_x_m/start_y_m = (" + fmt(p.start_x_m) + ", " + fmt(p.start_y_m) +
                     ") is out of range: the start must lie in [0, D_m] = [0, " + fmt(p.D_m) + "]");
}

EnvParams apply_overrides(EnvParams base, const nlohmann::json& overrides, const std::string& where) {
  if (!overrides.is_object()) throw InputError(where + " must be a JSON object of parameter overrides");
  for (const auto& [key, value] : overrides.items()) {
    const Field* found = nullptr;
    for (const auto& f : fields())
      if (key == f.key) found = &f;
    if (!found) {
      std::string known;
      for (const auto& f : fields()) known += std::string(known.empty() ? "" : ", ") + f.key;
      throw InputError(where + "." + key + " is not a known parameter; known: " + known);
    }
    const bool is_int = std::holds_alternative<int EnvParams::*>(found->member);
    if (!value.is_number() || (is_int && !value.is_number_integer()))
      throw InputError(where + "." + key + " has the wrong type (" + value.type_name() + "): must be " +
                       range_text(*found));
    const double v = value.get<double>();
    check_range(*found, v, where);
    std::visit([&](auto m) { base.*m = static_cast<std::remove_reference_t<decltype(base.*m)>>(v); },
               found->member);
  }
  validate(base);
  return base;
}

void to_json(nlohmann::json& j, const EnvParams& p) {
  j = nlohmann::json::object();
  for (const auto& f : fields()) {
    std::visit([&](auto m) { j[f.key] = p.*m; }, f.member);
  }
}

void from_json(const nlohmann::json& j, EnvParams& p) { p = apply_overrides(EnvParams{}, j); }

std::vector<std::string> describe_env_fields() {
  std::vector<std::string> out;
  const EnvParams d;
  for (const auto& f : fields())
    out.push_back(std::string(f.key) + " [" + f.unit + "] " + range_text(f) + ", default " + fmt(get_value(d, f)) +
                  ": " + f.meaning);
  return out;
}

}  // namespace uavvlc
