#pragma once
// Horizontal-plane geometry: the UAV flies at a fixed altitude, so every
// planner works with 2-D positions w_n = [x_n, y_n] (paper Sec. II-A).
#include <cmath>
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

inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double dist(Vec2 a, Vec2 b) { return norm(a - b); }
inline double dist2(Vec2 a, Vec2 b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

namespace geom {
// A closed disk: a GU's service region at the flight altitude, or a CETSP neighbourhood.
struct Disk {
  Vec2 c;
  double r = 0.0;
};
}  // namespace geom

// A planner's answer: waypoints of a polyline, the first one the start position.
using Path = std::vector<Vec2>;

double path_length(const Path& path);

inline void to_json(nlohmann::json& j, const Vec2& v) { j = nlohmann::json::array({v.x, v.y}); }
inline void from_json(const nlohmann::json& j, Vec2& v) {
  v.x = j.at(0).get<double>();
  v.y = j.at(1).get<double>();
}

}  // namespace uavvlc
