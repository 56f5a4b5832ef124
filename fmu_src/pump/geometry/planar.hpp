// Small planar-geometry kernel for the tooth-space integration: points, half-planes,
// Sutherland-Hodgman clipping of a polygon by a convex region, segment clipping and
// distances. Polygons are vertex lists, implicitly closed.
#pragma once

#include <cmath>
#include <span>
#include <vector>

namespace gp::pump::geometry {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline Vec2 polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }
inline Vec2 rotate(Vec2 p, double c, double s) { return {c * p.x - s * p.y, s * p.x + c * p.y}; }

// Closed half-plane dot(normal, p) <= offset.
struct HalfPlane {
  Vec2 normal;
  double offset = 0;
  double distance(Vec2 p) const { return dot(normal, p) - offset; }  // > 0 outside
};

// The wedge of polar angles [from, to] about the origin (to - from < pi), as two half-planes.
std::vector<HalfPlane> wedge(double from, double to);

double signedArea(const std::vector<Vec2>& polygon);  // > 0 for counter-clockwise

// Sutherland-Hodgman: polygon (any, possibly non-convex) clipped by each half-plane in turn,
// i.e. its intersection with their convex intersection. The result's area is exact for
// a non-convex input as well (degenerate zero-width bridges carry no area).
std::vector<Vec2> clip(std::vector<Vec2> polygon, std::span<const HalfPlane> region);

// Clips segment [a, b] to a convex region; false if nothing remains.
bool clipSegment(Vec2& a, Vec2& b, std::span<const HalfPlane> region);

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b);
// Minimum distance between two polylines (open vertex chains), exact for straight segments
// that do not cross.
double polylineDistance(std::span<const Vec2> first, std::span<const Vec2> second);

}  // namespace gp::pump::geometry
