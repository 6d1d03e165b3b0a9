#include "geom/geometry.hpp"

#include <algorithm>

namespace uavvlc {

double path_length(const Path& path) {
  if (path.empty()) return 0.0;
  return chain_length(path[0], path.size() - 1, [&](std::size_t k) { return path[k + 1]; }, false);
}

namespace geom {

Vec2 closest_on_segment(Vec2 a, Vec2 b, Vec2 q, double* t_out) {
  const Vec2 ab = b - a;
  const double L2 = dot(ab, ab);
  const double t = L2 > 0 ? std::clamp(dot(q - a, ab) / L2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = t;
  return a + t * ab;
}

PolylinePoint closest_on_polyline(const std::vector<Vec2>& v, Vec2 q) {
  PolylinePoint best;
  for (std::size_t e = 0; e + 1 < v.size(); ++e) {
    double t = 0.0;
    const Vec2 p = closest_on_segment(v[e], v[e + 1], q, &t);
    const double d2 = dist2(p, q);
    if (d2 < best.distance2) best = {static_cast<int>(e), t, p, d2};
  }
  return best;
}

Vec2 project_to_disk(Vec2 a, const Disk& d) {
  const Vec2 v = a - d.c;
  const double n = norm(v);
  if (n <= d.r) return a;
  return d.c + (d.r / n) * v;
}

}  // namespace geom
}  // namespace uavvlc
