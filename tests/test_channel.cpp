// Worked figures of the channel model (Eqs. 1-2, 8-11), pinned to 1e-6 relative, and the
// closed-form optimal altitude (Eq. (11)) against a numeric maximisation of f.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "env/channel.hpp"
#include "util/errors.hpp"

using namespace uavvlc;

#define EXPECT_REL(a, b) EXPECT_NEAR((a), (b), 1e-6 * std::abs(b))

TEST(Channel, LiteralPresetWorkedFigures) {
  const Channel ch(preset("paper-literal"));
  EXPECT_DOUBLE_EQ(ch.lambertian_order(), 1.0);
  EXPECT_REL(ch.concentrator_gain(), 3.0);
  EXPECT_REL(ch.sigma_w(), 1.145513e-8);
  EXPECT_REL(ch.H_th(), 1.981527e-6);
  EXPECT_REL(ch.lambda(), 6.942018);
  EXPECT_REL(ch.h0(), 3.471009);
  EXPECT_FALSE(ch.h00().has_value());  // m = 1: f'' = -2 < 0 everywhere
  EXPECT_NEAR(ch.best_capacity(10.0), 8.947, 5e-4);
  EXPECT_DOUBLE_EQ(ch.optimal_altitude(), 10.0);  // h_min >= h0
  EXPECT_EQ(ch.service_radius(10.0), 0.0);
  EXPECT_REL(ch.max_serving_altitude(), 6.942018);
}

TEST(Channel, CalibratedPresetWorkedFigures) {
  const Channel ch(preset("paper-calibrated"));
  EXPECT_NEAR(ch.H_th(), 1.412652e-7, 1e-6 * 1.412652e-7);
  // lambda = 26.0 and h* = 13.0 to the printed precision (C_th = 6.19 was rounded).
  EXPECT_NEAR(ch.lambda(), 26.0, 1e-3);
  EXPECT_NEAR(ch.optimal_altitude(), 13.0, 1e-3);
  EXPECT_REL(ch.optimal_altitude(), ch.h0());
  EXPECT_REL(ch.service_radius(ch.h0()), ch.h0());  // m = 1: r(h0) = h0
  EXPECT_NEAR(ch.reception_radius(13.0), 22.5167, 1e-4);
  EXPECT_REL(ch.reception_radius(13.0), 13.0 * std::tan(M_PI / 3));
}

TEST(Channel, GainMatchesEq7AndCapacityThreshold) {
  const Channel ch(preset("paper-calibrated"));
  const double h = 13.0, m = ch.lambertian_order();
  for (double d : {0.0, 3.0, 9.5, 13.0, 20.0}) {
    const double eq7 = (m + 1) * 1e-4 * ch.concentrator_gain() / (2 * M_PI) * std::pow(h, m + 1) /
                       std::pow(h * h + d * d, (m + 3) / 2);
    EXPECT_REL(ch.gain_at(d, h), eq7);
  }
  EXPECT_EQ(ch.gain_at(22.6, h), 0.0);  // outside the FOV (psi > Psi_c)
  // At the service radius the capacity is exactly C_th.
  EXPECT_REL(ch.capacity(ch.gain_at(ch.service_radius(h), h)), 6.19);
  EXPECT_REL(ch.capacity(ch.H_th()), 6.19);
  // General positions: only relative geometry matters.
  EXPECT_REL(ch.gain({10, 20, 13}, {13, 24, 0}), ch.gain_at(5.0, 13.0));
}

TEST(Channel, ServiceRadiusIsTheGainThreshold) {
  const Channel ch(preset("paper-calibrated"));
  for (double h : {10.0, 13.0, 18.0, 25.0}) {
    const double r = ch.service_radius(h);
    ASSERT_GT(r, 0.0);
    EXPECT_GE(ch.gain_at(r * (1 - 1e-9), h), ch.H_th());
    EXPECT_LT(ch.gain_at(r * (1 + 1e-9), h), ch.H_th());
  }
}

// Numeric argmax of f over [h_min, h_hi] by golden section after a coarse grid.
static double numeric_argmax(const Channel& ch, double lo, double hi) {
  double best = lo;
  for (int k = 0; k <= 20000; ++k) {
    const double h = lo + (hi - lo) * k / 20000.0;
    if (ch.f(h) > ch.f(best)) best = h;
  }
  double a = std::max(lo, best - (hi - lo) / 20000.0), b = std::min(hi, best + (hi - lo) / 20000.0);
  const double gr = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double c = b - gr * (b - a), d = a + gr * (b - a);
    (ch.f(c) > ch.f(d) ? b : a) = (ch.f(c) > ch.f(d) ? d : c);
  }
  return 0.5 * (a + b);
}

TEST(Channel, ClosedFormOptimalAltitudeMatchesNumericMax) {
  // Several Lambertian orders (m != 1 exercises h00) and thresholds.
  for (double phi : {40.0, 50.0, 60.0, 70.0})
    for (double cth : {4.0, 5.0, 6.19, 7.0}) {
      EnvParams p = preset("paper-calibrated");
      p.Phi_half_deg = phi;
      p.C_th_bps_hz = cth;
      p.h_min_m = 1.0;
      const Channel ch(p);
      const double hi = ch.max_serving_altitude();
      const double num = numeric_argmax(ch, p.h_min_m, hi);
      const double closed = ch.optimal_altitude();
      SCOPED_TRACE("phi=" + std::to_string(phi) + " cth=" + std::to_string(cth));
      EXPECT_NEAR(closed, num, 1e-5 * std::max(1.0, num));
      if (auto h00 = ch.h00()) {
        EXPECT_LE(*h00, ch.h0());
      }
    }
}

TEST(Channel, OptimalAltitudeClampsToHmin) {
  EnvParams p = preset("paper-calibrated");
  p.h_min_m = 15.0;  // above h0 = 13
  const Channel ch(p);
  EXPECT_DOUBLE_EQ(ch.optimal_altitude(), 15.0);
}

TEST(Channel, FeasibilityCheck) {
  const Channel lit(preset("paper-literal"));
  try {
    check_feasible(lit, lit.optimal_altitude());
    FAIL() << "literal preset must be infeasible";
  } catch (const InfeasibleError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("8.94"), std::string::npos) << msg;   // best capacity at h_min
    EXPECT_NE(msg.find("6.94"), std::string::npos) << msg;   // altitude band
    EXPECT_NE(msg.find("C_th"), std::string::npos) << msg;
  }
  const Channel cal(preset("paper-calibrated"));
  EXPECT_NO_THROW(check_feasible(cal, 13.0));
  using ::testing::HasSubstr;
  EXPECT_THAT([&] { check_feasible(cal, 9.0); },  // below h_min
              ::testing::ThrowsMessage<InputError>(HasSubstr("altitude h = 9 m is out of range: must be >= h_min_m = 10 m")));
  EXPECT_THAT([&] { check_feasible(cal, 26.5); },  // above lambda: empty region
              ::testing::ThrowsMessage<InfeasibleError>(HasSubstr("infeasible physics: at altitude h = 26.5 m")));
  EXPECT_THAT([&] { check_feasible(cal, 30.0); }, ::testing::ThrowsMessage<InfeasibleError>(HasSubstr("[10, 25.99")));
}
