#include "env/channel.hpp"

#include <cmath>
#include <sstream>

#include "util/errors.hpp"

namespace uavvlc {
namespace {
constexpr double kDeg = M_PI / 180.0;
// m = 1 exactly for Phi_1/2 = 60 deg, but cos(60 deg) rounds to 0.5000000000000001.
constexpr double kOrderTol = 1e-9;
}  // namespace

Channel::Channel(const EnvParams& p) : p_(p) {
  m_ = -std::log(2.0) / std::log(std::cos(p.Phi_half_deg * kDeg));
  if (std::abs(m_ - std::round(m_)) < kOrderTol) m_ = std::round(m_);
  const double s = std::sin(p.Psi_c_deg * kDeg);
  g_ = p.n_r * p.n_r / (s * s);
  tan_psi_c_ = std::tan(p.Psi_c_deg * kDeg);
  cos_psi_c_ = std::cos(p.Psi_c_deg * kDeg);
  // sigma_w^2 in dBm -> W, then the standard deviation.
  sigma_w_ = std::sqrt(std::pow(10.0, p.sigma_w2_dBm / 10.0) * 1e-3);
  // Solve Eq. (2) for H at C = C_th.
  H_th_ = std::sqrt((std::pow(2.0, 2.0 * p.C_th_bps_hz) - 1.0) * 2.0 * M_PI / std::exp(1.0)) * sigma_w_ /
          (p.xi * p.P_W);
  const double A = p.A_cm2 * 1e-4;
  lambda_ = std::pow((m_ + 1.0) * A * g_ / (2.0 * M_PI * H_th_), 2.0 / (m_ + 3.0));
}

double Channel::gain(const Vec3& uav, const Vec3& gu) const {
  const double dx = uav.x - gu.x, dy = uav.y - gu.y, dz = uav.z - gu.z;
  const double d2 = dx * dx + dy * dy + dz * dz;
  if (d2 <= 0.0 || dz <= 0.0) return 0.0;
  const double cos_angle = dz / std::sqrt(d2);  // cos(phi) = cos(psi) = h / d
  if (cos_angle < cos_psi_c_) return 0.0;        // psi > Psi_c: outside the FOV, g = 0
  const double A = p_.A_cm2 * 1e-4;
  return (m_ + 1.0) * A / (2.0 * M_PI * d2) * g_ * std::pow(cos_angle, m_) * cos_angle;
}

double Channel::gain_at(double d_xy, double h) const { return gain({d_xy, 0.0, h}, {0.0, 0.0, 0.0}); }

double Channel::capacity(double H) const {
  const double snr = p_.xi * p_.P_W * H / sigma_w_;
  return 0.5 * std::log2(1.0 + std::exp(1.0) / (2.0 * M_PI) * snr * snr);
}

double Channel::f(double h) const { return lambda_ * std::pow(h, 2.0 * (m_ + 1.0) / (m_ + 3.0)) - h * h; }

double Channel::h0() const { return std::pow((m_ + 1.0) * lambda_ / (m_ + 3.0), (m_ + 3.0) / 4.0); }

std::optional<double> Channel::h00() const {
  if (m_ <= 1.0) return std::nullopt;
  return std::pow((m_ * m_ - 1.0) * lambda_ / ((m_ + 3.0) * (m_ + 3.0)), (m_ + 3.0) / 4.0);
}

double Channel::optimal_altitude() const {
  const double h_min = p_.h_min_m, h_0 = h0();
  if (h_min >= h_0 || f(h_min) >= f(h_0)) return h_min;
  return h_0;
}

double Channel::max_serving_altitude() const { return std::pow(lambda_, (m_ + 3.0) / 4.0); }

double Channel::reception_radius(double h) const { return h * tan_psi_c_; }

double Channel::service_radius(double h) const {
  const double fh = f(h);
  if (!(fh > 0.0)) return 0.0;
  return std::min(std::sqrt(fh), reception_radius(h));
}

void check_feasible(const Channel& ch, double h) {
  const auto& p = ch.params();
  std::ostringstream o;
  o.precision(6);
  if (!std::isfinite(h) || h < p.h_min_m) {
    o << "altitude h = " << h << " m is out of range: must be >= h_min_m = " << p.h_min_m << " m";
    throw InputError(o.str());
  }
  if (ch.service_radius(h) > 0.0) return;
  const double h_top = ch.max_serving_altitude();
  o << "infeasible physics: at altitude h = " << h << " m no GU can ever be served. The best capacity there "
    << "(UAV straight above a GU) is " << ch.best_capacity(h) << " bit/s/Hz < C_th = " << p.C_th_bps_hz
    << " bit/s/Hz. Service needs h < " << h_top << " m (where f(h) > 0), ";
  if (h_top <= p.h_min_m) {
    // C_th at which h_min would still serve a GU straight below.
    o << "which is below h_min = " << p.h_min_m << " m, so no allowed altitude serves; at h_min the largest "
      << "feasible C_th is " << ch.best_capacity(p.h_min_m) << " bit/s/Hz (preset paper-calibrated uses 6.19).";
  } else {
    o << "so choose an altitude in [" << p.h_min_m << ", " << h_top << ") m.";
  }
  throw InfeasibleError(o.str());
}

}  // namespace uavvlc
