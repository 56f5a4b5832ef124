#include "pump/geometry/gear_outline.hpp"

#include <algorithm>
#include <cmath>

namespace gp::pump::geometry {
namespace {

// Trailing half of a tooth space: tip centre of the trailing tooth (angle -pi/z), half tip
// land, front flank down to its start, radial flank below the base circle if any, half the
// root arc up to (not including) the space centre line.
std::vector<Vec2> trailingHalf(const ToothProfile& p, const OutlineResolution& res, int& flankBegin, int& flankEnd) {
  std::vector<Vec2> pts;
  const double toothCentre = -p.halfPitchAngle();
  const double tipHalf = p.tipHalfAngle();
  for (int k = 0; k <= res.tipLandPoints; ++k)
    pts.push_back(polar(p.tipRadius, toothCentre + tipHalf * k / res.tipLandPoints));
  flankBegin = static_cast<int>(pts.size()) - 1;  // the tip corner
  // Involute in roll angle t = tan(alpha_r): r = r_b sqrt(1 + t^2).
  const double rStart = p.flankStartRadius();
  const double tTip = std::sqrt(std::max(0.0, p.tipRadius * p.tipRadius / (p.baseRadius * p.baseRadius) - 1.0));
  const double tStart = std::sqrt(std::max(0.0, rStart * rStart / (p.baseRadius * p.baseRadius) - 1.0));
  for (int k = 1; k <= res.flankPoints; ++k) {
    const double t = tTip + (tStart - tTip) * k / res.flankPoints;
    const double r = (k == res.flankPoints) ? rStart : p.baseRadius * std::sqrt(1.0 + t * t);
    pts.push_back(polar(r, toothCentre + p.halfAngle(r)));
  }
  const double rootStartAngle = toothCentre + p.halfAngle(rStart);
  if (p.rootRadius < rStart) pts.push_back(polar(p.rootRadius, rootStartAngle));  // radial flank
  flankEnd = static_cast<int>(pts.size()) - 1;
  for (int k = 1; k < res.rootPoints; ++k)
    pts.push_back(polar(p.rootRadius, rootStartAngle * (1.0 - static_cast<double>(k) / res.rootPoints)));
  return pts;
}

Vec2 mirror(Vec2 v) { return {v.x, -v.y}; }

}  // namespace

ToothSpaceOutline toothSpaceOutline(const ToothProfile& p, const OutlineResolution& res) {
  ToothSpaceOutline out;
  std::vector<Vec2> half = trailingHalf(p, res, out.trailingFlankBegin, out.trailingFlankEnd);
  const int h = static_cast<int>(half.size());
  out.points = half;
  out.points.push_back({p.rootRadius, 0.0});  // space centre on the root circle
  for (int k = h - 1; k >= 0; --k) out.points.push_back(mirror(half[k]));
  // Index of the mirror of half[k] is h + 1 + (h - 1 - k) = 2h - k.
  out.leadingFlankBegin = 2 * h - out.trailingFlankEnd;
  out.leadingFlankEnd = 2 * h - out.trailingFlankBegin;
  return out;
}

std::vector<Vec2> toothOutline(const ToothProfile& p, const OutlineResolution& res) {
  const ToothSpaceOutline space = toothSpaceOutline(p, res);
  const std::size_t centre = (space.points.size() - 1) / 2;  // root centre index
  const double a = p.halfPitchAngle();
  std::vector<Vec2> pts;
  // Leading half of the space is the rear half of the tooth at +pi/z: rotate by -pi/z.
  for (std::size_t k = centre; k < space.points.size(); ++k) pts.push_back(rotate(space.points[k], std::cos(a), -std::sin(a)));
  // Trailing half of the space is the front half of the tooth at -pi/z: rotate by +pi/z.
  for (std::size_t k = 1; k <= centre; ++k) pts.push_back(rotate(space.points[k], std::cos(a), std::sin(a)));
  return pts;
}

std::vector<Vec2> gearOutline(const ToothProfile& p, const OutlineResolution& res) {
  const ToothSpaceOutline space = toothSpaceOutline(p, res);
  std::vector<Vec2> pts;
  pts.reserve(p.teeth * space.points.size());
  for (int k = 0; k < p.teeth; ++k) {
    const double angle = 2.0 * p.halfPitchAngle() * k;
    const double c = std::cos(angle), s = std::sin(angle);
    for (std::size_t i = 0; i + 1 < space.points.size(); ++i) pts.push_back(rotate(space.points[i], c, s));
  }
  return pts;
}

}  // namespace gp::pump::geometry
