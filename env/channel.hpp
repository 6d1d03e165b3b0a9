#pragma once
// The VLC channel of Sec. II-A and the altitude analysis of Sec. III-B.
// The GU's LED points up and the UAV's photodiode points down, so the
// irradiance angle phi equals the incidence angle psi (Eq. (7)).
#include <optional>

#include "env/params.hpp"

namespace uavvlc {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

class Channel {
 public:
  explicit Channel(const EnvParams& p);  // p must be valid (validate())

  double lambertian_order() const { return m_; }     // m = -ln 2 / ln cos(Phi_1/2)
  double concentrator_gain() const { return g_; }    // g = n_r^2 / sin^2(Psi_c) inside the FOV
  double sigma_w() const { return sigma_w_; }        // noise std [W^0.5 units as in Eq. (2)]
  double H_th() const { return H_th_; }              // gain giving C = C_th in Eq. (2)
  double lambda() const { return lambda_; }          // lambda of Eq. (8)

  // Eq. (1): gain between a UAV at `uav` and a GU at `gu` (0 outside the FOV).
  double gain(const Vec3& uav, const Vec3& gu) const;
  // Eq. (7): the same for a horizontal distance d_xy at altitude h.
  double gain_at(double d_xy, double h) const;
  // Eq. (2): capacity in bit/s/Hz for a gain H.
  double capacity(double H) const;
  // Best capacity at altitude h (UAV straight above the GU).
  double best_capacity(double h) const { return capacity(gain_at(0.0, h)); }

  // Eq. (8): f(h) = lambda h^(2(m+1)/(m+3)) - h^2, the squared threshold radius.
  double f(double h) const;
  // Zero of f' (Eq. (9)): h0 = ((m+1) lambda / (m+3))^((m+3)/4).
  double h0() const;
  // Zero of f'' (Eq. (10)); only exists for m > 1 (for m <= 1 f is concave on h > 0,
  // and the paper's formula divides by m^2 - 1).
  std::optional<double> h00() const;
  // Eq. (11): the optimal altitude given h_min.
  double optimal_altitude() const;
  // Largest altitude with a non-empty service region: f(h) > 0 <=> h < lambda^((m+3)/4).
  double max_serving_altitude() const;

  // Reception radius d^{xy,max} = h tan(Psi_c) (Sec. III-C).
  double reception_radius(double h) const;
  // Service radius d^{xy,th}: H >= H_th <=> d_xy <= sqrt(f(h)), within the FOV.
  // 0 when the service region is empty.
  double service_radius(double h) const;

  const EnvParams& params() const { return p_; }

 private:
  EnvParams p_;
  double m_, g_, sigma_w_, H_th_, lambda_, tan_psi_c_, cos_psi_c_;
};

// Throws InfeasibleError, in plain words, when altitude h cannot serve any GU or
// lies below h_min: the best capacity there vs C_th and the altitude band that serves.
void check_feasible(const Channel& ch, double h);

}  // namespace uavvlc
