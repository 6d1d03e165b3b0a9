// Parameters: presets, strict JSON loading, and every bad-input path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "util/errors.hpp"
#include "env/params.hpp"

using namespace uavvlc;
using nlohmann::json;

static std::string error_of(const json& overrides) {
  try {
    apply_overrides(preset("paper-calibrated"), overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, PresetsAsPrinted) {
  const EnvParams lit = preset("paper-literal");
  EXPECT_EQ(lit.K_up, 1);
  EXPECT_EQ(lit.C_th_bps_hz, 10.0);
  EXPECT_EQ(lit.d_max_m, 2.0);
  EXPECT_EQ(lit.D_m, 100.0);
  EXPECT_EQ(lit.sigma_w2_dBm, -128.82);
  EXPECT_EQ(preset("paper-calibrated").C_th_bps_hz, 6.19);
  EXPECT_THAT([] { preset("paper"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("preset = \"paper\" is unknown: must be one of")));
}

TEST(Params, JsonRoundTrip) {
  EnvParams p = preset("paper-literal");
  p.K_up = 3;
  p.start_x_m = 50;
  const json j = p;
  const EnvParams q = j.get<EnvParams>();
  EXPECT_EQ(json(q), j);
}

TEST(Params, RejectsUnknownKeyWithTheKnownOnes) {
  const auto msg = error_of({{"C_th", 10}});
  EXPECT_NE(msg.find("env.C_th is not a known parameter"), std::string::npos) << msg;
  EXPECT_NE(msg.find("C_th_bps_hz"), std::string::npos) << msg;
}

TEST(Params, RejectsWrongTypes) {
  EXPECT_NE(error_of({{"d_max_m", "2"}}).find("env.d_max_m has the wrong type"), std::string::npos);
  EXPECT_NE(error_of({{"K_up", 1.5}}).find("env.K_up has the wrong type"), std::string::npos);
  EXPECT_NE(error_of({{"K_up", true}}).find("env.K_up"), std::string::npos);
  EXPECT_NE(error_of(json::array()).find("object"), std::string::npos);
}

TEST(Params, RejectsOutOfRangeNamingTheRange) {
  auto msg = error_of({{"d_max_m", 0}});
  EXPECT_NE(msg.find("env.d_max_m = 0 is out of range: must be a number in (0.0, 10000.0]"), std::string::npos) << msg;
  msg = error_of({{"K_up", 0}});
  EXPECT_NE(msg.find("env.K_up = 0 is out of range: must be an integer in [1, 1000]"), std::string::npos) << msg;
  EXPECT_NE(error_of({{"D_m", -5}}).find("env.D_m"), std::string::npos);
  EXPECT_NE(error_of({{"Psi_c_deg", 90}}).find("env.Psi_c_deg"), std::string::npos);
  EXPECT_NE(error_of({{"h_min_m", 0}}).find("env.h_min_m"), std::string::npos);
  EXPECT_NE(error_of({{"start_x_m", 150}}).find("start"), std::string::npos);
  EXPECT_NE(error_of({{"C_th_bps_hz", 1e300 * 1e300}}).find("env.C_th_bps_hz"), std::string::npos);  // inf
}

TEST(Params, ValidateCatchesNaN) {
  EnvParams p;
  p.P_W = std::nan("");
  EXPECT_THAT([&] { validate(p); }, ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("P_W = nan is out of range")));
}

TEST(Params, DescribeListsEveryField) {
  const auto lines = describe_env_fields();
  EXPECT_EQ(lines.size(), json(EnvParams{}).size());
}

TEST(Params, RejectsAnAreaTooManySlotsAcross) {
  // d_max = 1e-5 m over D = 100 m: 1e7 slots across (found while fuzzing the replay).
  const auto msg = error_of({{"d_max_m", 1e-5}});
  EXPECT_NE(msg.find("env.D_m / env.d_max_m"), std::string::npos) << msg;
  EXPECT_EQ(error_of({{"d_max_m", 1e-4}}), "");  // exactly 1e6 slots: allowed
}
