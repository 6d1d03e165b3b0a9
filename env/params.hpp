#pragma once
// Every symbol of the paper's system model (Sec. II, IV) with its unit.
// Loaded from JSON with strict checks: unknown keys, wrong types and values out
// of range are rejected with a message naming the key and the allowed range.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/params.hpp"

namespace uavvlc {

struct EnvParams {
  int K_up = 1;                   // max GUs served per slot, Eq. (5a)
  double Phi_half_deg = 60.0;     // transmitter semi-angle at half power Phi_1/2
  double Psi_c_deg = 60.0;        // receiver field-of-view half-angle Psi_c
  double P_W = 10.0;              // GU transmit power P
  double sigma_w2_dBm = -128.82;  // noise power sigma_w^2
  double xi = 0.9;                // illumination response factor
  double d_max_m = 2.0;           // max flight per slot, Eq. (5c)
  double C_th_bps_hz = 6.19;      // capacity threshold C_th (paper-calibrated; printed: 10)
  double D_m = 100.0;             // side of the D x D area
  double n_r = 1.5;               // refractive index of the concentrator
  double A_cm2 = 1.0;             // detector area A
  double h_min_m = 10.0;          // safe flight altitude
  double start_x_m = 0.0;         // start position (not given in the paper)
  double start_y_m = 0.0;
};

// Presets (docs/paper.md): "paper-literal" (every value as printed, infeasible)
// and "paper-calibrated" (C_th = 6.19 so that Eq. (11) gives h* = 13 m).
std::vector<std::string> preset_names();
EnvParams preset(const std::string& name);  // throws InputError for an unknown name

// Checks each field's range and the cross-field rules (start inside the area).
void validate(const EnvParams& p);

// Applies a JSON object of overrides ({"C_th_bps_hz": 10, ...}) onto `base`,
// validating every key; returns the result. Throws InputError naming the key.
EnvParams apply_overrides(EnvParams base, const nlohmann::json& overrides, const std::string& where = "env");

// The declaration of every field (key, unit, range, meaning; the default is the member
// initializer above), bound to `p`: the one table every check, listing and document reads.
ParamTable env_param_table(EnvParams& p);
// The entries of env_param_table, with the paper-calibrated defaults.
std::vector<ParamInfo> env_param_infos();
// Every field as JSON, in the table's keys (what to_json writes).
nlohmann::json json_of_fields(const EnvParams& p);

void to_json(nlohmann::json& j, const EnvParams& p);
// Strict: every key must be known; missing keys keep the paper-calibrated value.
void from_json(const nlohmann::json& j, EnvParams& p);

// One line per field for --help and docs/parameters.md: "key [unit] (range): meaning".
std::vector<std::string> describe_env_fields();

}  // namespace uavvlc
