#include "pump/geometry/planar.hpp"

#include <algorithm>
#include <limits>

namespace gp::pump::geometry {

std::vector<HalfPlane> wedge(double from, double to) {
  // Left of the ray at 'from' and right of the ray at 'to'.
  return {HalfPlane{{std::sin(from), -std::cos(from)}, 0.0}, HalfPlane{{-std::sin(to), std::cos(to)}, 0.0}};
}

double signedArea(const std::vector<Vec2>& polygon) {
  double twice = 0;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) twice += cross(polygon[k], polygon[(k + 1) % n]);
  return 0.5 * twice;
}

std::vector<Vec2> clip(std::vector<Vec2> polygon, std::span<const HalfPlane> region) {
  std::vector<Vec2> out;
  for (const HalfPlane& h : region) {
    if (polygon.empty()) break;
    out.clear();
    out.reserve(polygon.size() + 8);
    const std::size_t n = polygon.size();
    Vec2 prev = polygon[n - 1];
    double dPrev = h.distance(prev);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 cur = polygon[k];
      const double dCur = h.distance(cur);
      if ((dCur <= 0) != (dPrev <= 0)) {
        const double t = dPrev / (dPrev - dCur);
        out.push_back(prev + t * (cur - prev));
      }
      if (dCur <= 0) out.push_back(cur);
      prev = cur;
      dPrev = dCur;
    }
    polygon.swap(out);
  }
  return polygon;
}

bool clipSegment(Vec2& a, Vec2& b, std::span<const HalfPlane> region) {
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  for (const HalfPlane& h : region) {
    const double da = h.distance(a);
    const double rate = dot(h.normal, d);
    if (rate == 0.0) {
      if (da > 0) return false;
      continue;
    }
    const double t = -da / rate;
    if (rate > 0) t1 = std::min(t1, t);
    else t0 = std::max(t0, t);
    if (t0 >= t1) return false;
  }
  const Vec2 a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  double t = len2 > 0 ? dot(p - a, d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * d));
}

double polylineDistance(std::span<const Vec2> first, std::span<const Vec2> second) {
  // Brute force over vertex-segment pairs, pruned by bounding boxes of blocks of segments
  // and then of single segments: once a close pair is found almost every block is
  // rejected by one box test.
  constexpr std::size_t kBlock = 8;
  struct Box {
    double x0, y0, x1, y1;
  };
  auto boxDistance2 = [](const Box& b, Vec2 p) {
    const double dx = std::max({0.0, b.x0 - p.x, p.x - b.x1});
    const double dy = std::max({0.0, b.y0 - p.y, p.y - b.y1});
    return dx * dx + dy * dy;
  };
  double best2 = std::numeric_limits<double>::infinity();
  auto oneWay = [&](std::span<const Vec2> pts, std::span<const Vec2> chain) {
    if (chain.size() < 2) return;
    const std::size_t segments = chain.size() - 1;
    std::vector<Box> blocks;
    for (std::size_t b = 0; b < segments; b += kBlock) {
      Box box{chain[b].x, chain[b].y, chain[b].x, chain[b].y};
      for (std::size_t k = b; k <= std::min(b + kBlock, segments); ++k) {
        box.x0 = std::min(box.x0, chain[k].x), box.x1 = std::max(box.x1, chain[k].x);
        box.y0 = std::min(box.y0, chain[k].y), box.y1 = std::max(box.y1, chain[k].y);
      }
      blocks.push_back(box);
    }
    for (const Vec2& p : pts)
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        if (boxDistance2(blocks[b], p) >= best2) continue;
        for (std::size_t k = b * kBlock; k < std::min((b + 1) * kBlock, segments); ++k) {
          const Vec2 a = chain[k], c = chain[k + 1];
          const Box seg{std::min(a.x, c.x), std::min(a.y, c.y), std::max(a.x, c.x), std::max(a.y, c.y)};
          if (boxDistance2(seg, p) >= best2) continue;
          const double d = pointSegmentDistance(p, a, c);
          best2 = std::min(best2, d * d);
        }
      }
  };
  oneWay(first, second);
  oneWay(second, first);
  return std::sqrt(best2);
}

}  // namespace gp::pump::geometry
