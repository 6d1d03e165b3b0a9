#pragma once
// Horizontal-plane geometry: the UAV flies at a fixed altitude, so every planner, the
// judge and the bound work with 2-D positions w_n = [x_n, y_n] (paper Sec. II-A).
// Points, segments, polylines and disks, each operation written once here.
#include <cmath>
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace uavvlc {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
};

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double dist(Vec2 a, Vec2 b) { return norm(a - b); }
inline double dist2(Vec2 a, Vec2 b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// A planner's answer: waypoints of a polyline, the first one the start position.
using Path = std::vector<Vec2>;

// Length of start -> at(0) -> ... -> at(n - 1) (-> start if closed and n > 0), summed in
// that order: the one loop behind every length below, so that equal paths give equal bits.
template <class At>
double chain_length(Vec2 start, std::size_t n, At at, bool closed) {
  double len = 0.0;
  Vec2 prev = start;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 p = at(k);
    len += dist(prev, p);
    prev = p;
  }
  if (closed && n > 0) len += dist(prev, start);
  return len;
}
// Length of the polyline path[0] -> path[1] -> ...
double path_length(const Path& path);
// Length of start -> points[0] -> ... (-> start if closed).
inline double path_length(Vec2 start, const std::vector<Vec2>& points, bool closed) {
  return chain_length(start, points.size(), [&](std::size_t k) { return points[k]; }, closed);
}

inline void to_json(nlohmann::json& j, const Vec2& v) { j = nlohmann::json::array({v.x, v.y}); }
inline void from_json(const nlohmann::json& j, Vec2& v) {
  v.x = j.at(0).get<double>();
  v.y = j.at(1).get<double>();
}

namespace geom {

// A closed disk: a GU's service region at the flight altitude, or a CETSP neighbourhood.
struct Disk {
  Vec2 c;
  double r = 0.0;
};

// The point of segment [a, b] nearest to q; *t (if given) its parameter in [0, 1]
// (0 for a degenerate segment).
Vec2 closest_on_segment(Vec2 a, Vec2 b, Vec2 q, double* t = nullptr);
inline double segment_distance(Vec2 a, Vec2 b, Vec2 q) { return dist(closest_on_segment(a, b, q), q); }

// The point of a polyline nearest to q: on `segment` (from vertex segment to segment + 1)
// at parameter t; the first such segment when several are equally near.
struct PolylinePoint {
  int segment = -1;  // -1: the polyline has no segment (fewer than two vertices)
  double t = 0.0;
  Vec2 point;
  double distance2 = INFINITY;  // squared distance to q
};
PolylinePoint closest_on_polyline(const std::vector<Vec2>& vertices, Vec2 q);

// The point of disk d nearest to a.
Vec2 project_to_disk(Vec2 a, const Disk& d);

}  // namespace geom
}  // namespace uavvlc
