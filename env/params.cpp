#include "env/params.hpp"

#include <sstream>

#include "util/errors.hpp"

namespace uavvlc {
namespace {

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

}  // namespace

// The single declaration of the environment's parameters: JSON keys, units, ranges and meanings;
// EnvParams' member initializers are the defaults (paper-calibrated).
ParamTable env_param_table(EnvParams& p) {
  const ParamBounds open_90{0, 90, true, true};
  ParamTable t;
  t.add("K_up", p.K_up, {1, 1000}, "max GUs served in one slot, Eq. (5a)", "GUs/slot");
  t.add("Phi_half_deg", p.Phi_half_deg, open_90, "LED semi-angle at half power Phi_1/2", "deg");
  t.add("Psi_c_deg", p.Psi_c_deg, open_90, "receiver FOV half-angle Psi_c", "deg");
  t.add("P_W", p.P_W, {0, 1e6, true}, "GU transmit power P", "W");
  t.add("sigma_w2_dBm", p.sigma_w2_dBm, {-300, 100}, "noise power sigma_w^2", "dBm");
  t.add("xi", p.xi, {0, 1e3, true}, "illumination response factor xi", "1");
  t.add("d_max_m", p.d_max_m, {0, 1e4, true}, "max flight distance per slot d_max, Eq. (5c)", "m");
  t.add("C_th_bps_hz", p.C_th_bps_hz, {0, 100, true}, "capacity threshold C_th (paper-literal: 10)", "bit/s/Hz");
  t.add("D_m", p.D_m, {0, 1e6, true}, "side of the D x D area", "m");
  t.add("n_r", p.n_r, {1, 5}, "concentrator refractive index n_r", "1");
  t.add("A_cm2", p.A_cm2, {0, 1e4, true}, "photodiode detector area A", "cm^2");
  t.add("h_min_m", p.h_min_m, {0, 1e4, true}, "minimum safe altitude h_min", "m");
  t.add("start_x_m", p.start_x_m, {0, 1e6}, "start x (within [0, D])", "m");
  t.add("start_y_m", p.start_y_m, {0, 1e6}, "start y (within [0, D])", "m");
  return t;
}

std::vector<ParamInfo> env_param_infos() {
  EnvParams d;
  return env_param_table(d).infos();
}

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
  EnvParams copy = p;
  env_param_table(copy).check(json_of_fields(p), "env");
  if (p.D_m / p.d_max_m > 1e6)
    throw InputError("env.D_m / env.d_max_m = " + fmt(p.D_m / p.d_max_m) +
                     " is out of range: must be <= 1e6 (slots needed to cross the area)");
  if (p.start_x_m > p.D_m || p.start_y_m > p.D_m)
    throw InputError("env.start_x_m/start_y_m = (" + fmt(p.start_x_m) + ", " + fmt(p.start_y_m) +
                     ") is out of range: the start must lie in [0, D_m] = [0, " + fmt(p.D_m) + "]");
}

EnvParams apply_overrides(EnvParams base, const nlohmann::json& overrides, const std::string& where) {
  if (!overrides.is_object()) throw InputError(where + " must be a JSON object of parameter overrides");
  env_param_table(base).assign(overrides, where);
  validate(base);
  return base;
}

nlohmann::json json_of_fields(const EnvParams& p) {
  EnvParams copy = p;
  return env_param_table(copy).values();
}

void to_json(nlohmann::json& j, const EnvParams& p) { j = json_of_fields(p); }

void from_json(const nlohmann::json& j, EnvParams& p) { p = apply_overrides(EnvParams{}, j); }

std::vector<std::string> describe_env_fields() {
  std::vector<std::string> out;
  for (const auto& f : env_param_infos())
    out.push_back(f.name + " [" + f.unit + "] " + range_text(f) + ", default " + f.default_value.dump() + ": " +
                  f.meaning);
  return out;
}

}  // namespace uavvlc
