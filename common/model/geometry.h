// Plane and space vectors of the scenario (docs/model.md: SI units, UAVs at fixed altitude H).
#pragma once

#include <cmath>

namespace skyweave {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
  // Not std::hypot: the C library's is chosen by the CPU at load time (common/math/elementary.h);
  // a square root is exact arithmetic, and no coordinate of the area comes near overflow.
  double norm() const { return std::sqrt(x * x + y * y); }
};

// 3-D distance between two points at heights ha and hb above their projections a and b.
inline double distance_3d(Vec2 a, double ha, Vec2 b, double hb) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = ha - hb;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace skyweave
