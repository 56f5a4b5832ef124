#include "pump/geometry/tooth_space_section.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace gp::pump::geometry {
namespace {
constexpr double kPi = std::numbers::pi;

double wrapToPi(double angle) { return std::remainder(angle, 2.0 * kPi); }

std::vector<Vec2> rotated(const std::vector<Vec2>& pts, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> out(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) out[k] = rotate(pts[k], c, s);
  return out;
}
}  // namespace

ToothSpaceSection::ToothSpaceSection(const ToothProfile& own, const ToothProfile& other, double centreDistance,
                                     double ownBoreRadius, double otherBoreRadius, double otherPhase,
                                     const std::array<Vec2, kDividingPoints>& dividing, const OutlineResolution& resolution)
    : own_(own),
      other_(other),
      centreDistance_(centreDistance),
      ownBore_(ownBoreRadius),
      ratio_(static_cast<double>(own.teeth) / static_cast<double>(other.teeth)),
      otherPhase_(otherPhase) {
  const double a = centreDistance;
  // Radical line of the two bore circles: equal power |p|^2 - R1^2 = |p - O2|^2 - R2^2.
  dividingLine_ = (a * a + ownBoreRadius * ownBoreRadius - otherBoreRadius * otherBoreRadius) / (2.0 * a);
  cuspAngle_ = dividingLine_ < ownBoreRadius ? std::acos(dividingLine_ / ownBoreRadius) : 0.0;
  meshHalfWidth_ = own.halfPitchAngle() + cuspAngle_;
  // Own side of D: five horizontal bands, each convex (D is monotone in y).
  auto below = [](double y) { return HalfPlane{{0.0, 1.0}, y}; };
  auto above = [](double y) { return HalfPlane{{0.0, -1.0}, -y}; };
  auto leftOf = [](Vec2 p, Vec2 q) {  // left of the upward segment p -> q
    const Vec2 d = q - p;
    return HalfPlane{{d.y, -d.x}, d.y * p.x - d.x * p.y};
  };
  const HalfPlane radical{{1.0, 0.0}, dividingLine_};
  constexpr int last = kDividingPoints - 1;
  bands_[0] = {below(dividing[0].y), radical};
  for (int k = 0; k < last; ++k)
    bands_[k + 1] = {above(dividing[k].y), below(dividing[k + 1].y), leftOf(dividing[k], dividing[k + 1])};
  bands_[last + 1] = {above(dividing[last].y), radical};
  maxDividingX_ = minDividingX_ = dividingLine_;
  for (const Vec2& p : dividing) {
    maxDividingX_ = std::max(maxDividingX_, p.x);
    minDividingX_ = std::min(minDividingX_, p.x);
  }
  // D seen from the own centre: angles increase from -cuspAngle to +cuspAngle.
  for (int k = 0; k < last; ++k) {
    const Vec2 p = dividing[k], q = dividing[k + 1];
    const Vec2 d = q - p;
    Vec2 n{d.y, -d.x};  // points to the right (away from the own centre, on the left)
    const double len = norm(n);
    n = (1.0 / len) * n;
    polar_[k] = {std::atan2(p.y, p.x), std::atan2(q.y, q.x), std::atan2(n.y, n.x), dot(n, p)};
  }
  polar_[0].from = -cuspAngle_;
  polar_[last - 1].to = cuspAngle_;
  spaceOutline_ = toothSpaceOutline(own, resolution);
  ownSolidSector_.push_back({0.0, 0.0});
  ownSolidSector_.insert(ownSolidSector_.end(), spaceOutline_.points.begin(), spaceOutline_.points.end());
  otherOutline_ = gearOutline(other, resolution);
  {
    const double otherCusp = std::acos(std::clamp((a - dividingLine_) / otherBoreRadius, -1.0, 1.0));
    fanSpaces_ = static_cast<int>(std::ceil(otherCusp / (2.0 * other.halfPitchAngle()))) + 1;
  }
  otherTooth_ = toothOutline(other, resolution);
  casingArea_ = 0.5 * ownBore_ * ownBore_ * 2.0 * own.halfPitchAngle() - signedArea(ownSolidSector_);
}

std::vector<Vec2> ToothSpaceSection::otherGear(double psi) const {
  // Teeth of the other gear at psi' = ratio psi + otherPhase + 2 pi j / z_o; its outline
  // has spaces at 2 pi k / z_o, i.e. teeth at pi / z_o + 2 pi k / z_o. Only the fan of the
  // other gear within fanSpaces_ spaces of the line of centres is returned, closed through
  // its centre: everything of the other solid that can lie on the own side of D (which is
  // seen from the other centre within its cusp angle) is inside that fan.
  const double angle = ratio_ * psi + otherPhase_ - other_.halfPitchAngle();
  const double c = std::cos(angle), s = std::sin(angle);
  const int z = other_.teeth;
  const int pps = static_cast<int>(otherOutline_.size()) / z;
  std::vector<Vec2> out;
  if (2 * fanSpaces_ + 1 >= z) {
    out.resize(otherOutline_.size());
    for (std::size_t k = 0; k < otherOutline_.size(); ++k) out[k] = rotate(otherOutline_[k], c, s);
  } else {
    const int k0 = static_cast<int>(std::lround(-angle * z / (2.0 * kPi)));
    const int first = (k0 - fanSpaces_) * pps, last = (k0 + fanSpaces_ + 1) * pps;
    const int n = static_cast<int>(otherOutline_.size());
    out.reserve(static_cast<std::size_t>(last - first + 2));
    out.push_back({0.0, 0.0});
    for (int i = first; i <= last; ++i) out.push_back(rotate(otherOutline_[((i % n) + n) % n], c, s));
  }
  // The map (X, Y) -> (a - X, Y) mirrors, so reverse to stay counter-clockwise.
  std::reverse(out.begin(), out.end());
  for (Vec2& p : out) p = {centreDistance_ - p.x, p.y};
  return out;
}

std::vector<Vec2> ToothSpaceSection::otherToothInSpace(double psi) const {
  const double angle = ratio_ * psi + otherPhase_;
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> out(otherTooth_.size());
  for (std::size_t k = 0; k < otherTooth_.size(); ++k) {
    const Vec2 p = rotate(otherTooth_[k], c, s);
    out[k] = {centreDistance_ - p.x, p.y};
  }
  return out;
}

double ToothSpaceSection::sectorBoreArea(double from, double to) const {
  // Polar integral of r_out^2 / 2 with r_out = min(R, r_D(phi)); D cuts the bore for
  // |phi| < cuspAngle, where on a segment r_D = d / cos(phi - theta) and r_D^2 / 2
  // integrates to d^2 tan(phi - theta) / 2.
  const double R = ownBore_;
  double area = 0.5 * R * R * (to - from);
  for (const PolarSegment& seg : polar_) {
    const double lo = std::max(from, seg.from), hi = std::min(to, seg.to);
    if (hi > lo)
      area -= 0.5 * R * R * (hi - lo) -
              0.5 * seg.distance * seg.distance * (std::tan(hi - seg.normalAngle) - std::tan(lo - seg.normalAngle));
  }
  return area;
}

double ToothSpaceSection::ownSideArea(const std::vector<Vec2>& polygon) const {
  double area = 0;
  for (const auto& band : bands_) area += signedArea(clip(polygon, band));
  return area;
}

template <class F>
void ToothSpaceSection::forOwnSideSegment(Vec2 a, Vec2 b, F&& f) const {
  for (const auto& band : bands_) {
    Vec2 p = a, q = b;
    if (clipSegment(p, q, band)) f(p, q);
  }
}

double ToothSpaceSection::area(double psi) const {
  psi = wrapToPi(psi);
  if (std::abs(psi) >= meshHalfWidth_) return casingArea_;
  const double from = psi - own_.halfPitchAngle(), to = psi + own_.halfPitchAngle();
  const std::vector<HalfPlane> sector = wedge(from, to);
  const double ownSolid = ownSideArea(rotated(ownSolidSector_, psi));
  const double otherSolid = ownSideArea(clip(otherGear(psi), sector));
  return sectorBoreArea(from, to) - ownSolid - otherSolid;
}

SectionLoads ToothSpaceSection::loads(double psi) const {
  psi = wrapToPi(psi);
  SectionLoads out;
  const double from = psi - own_.halfPitchAngle(), to = psi + own_.halfPitchAngle();
  // Pressure on a boundary segment a->b of a solid traversed with the solid on its left
  // pushes into the solid: F = p (-(b - a).y, (b - a).x), acting at the midpoint.
  auto addSegment = [](Vec2 a, Vec2 b, Vec2 centre, Vec2& force, double& moment) {
    const Vec2 f{-(b.y - a.y), b.x - a.x};
    force = force + f;
    moment += cross(0.5 * (a + b) - centre, f);
  };
  // Own gear: the space outline (increasing angle = counter-clockwise about the solid),
  // where it faces this TSV, i.e. on the own side of D.
  const std::vector<Vec2> outline = rotated(spaceOutline_.points, psi);
  const bool inMesh = std::abs(psi) < meshHalfWidth_;
  for (std::size_t k = 0; k + 1 < outline.size(); ++k) {
    const Vec2 a = outline[k], b = outline[k + 1];
    if (!inMesh || std::max(a.x, b.x) < minDividingX_) {  // wholly on the own side
      addSegment(a, b, {0.0, 0.0}, out.forceOnOwn, out.momentOnOwn);
      continue;
    }
    forOwnSideSegment(a, b, [&](Vec2 p, Vec2 q) { addSegment(p, q, {0.0, 0.0}, out.forceOnOwn, out.momentOnOwn); });
  }
  if (!inMesh) return out;
  // Other gear: its outline inside the sector on the own side of D.
  const std::vector<HalfPlane> sector = wedge(from, to);
  const std::vector<Vec2> otherPts = otherGear(psi);
  const Vec2 otherCentre{centreDistance_, 0.0};
  double counterClockwise = 0;
  const std::size_t n = otherPts.size();
  const bool fan = otherPts.size() != otherOutline_.size();  // fan closed through the centre (last point)
  for (std::size_t k = 0; k < n; ++k) {
    if (fan && (k + 2 >= n)) continue;  // the two chords to the centre are not gear surface
    Vec2 a = otherPts[k], b = otherPts[(k + 1) % n];
    if (a.x > maxDividingX_ && b.x > maxDividingX_) continue;
    if (!clipSegment(a, b, sector)) continue;
    forOwnSideSegment(a, b, [&](Vec2 p, Vec2 q) { addSegment(p, q, otherCentre, out.forceOnOther, counterClockwise); });
  }
  out.momentOnOther = -counterClockwise;  // the other gear turns clockwise
  return out;
}

double ToothSpaceSection::trailingGap(double psi) const {
  const std::vector<Vec2> outline = rotated(spaceOutline_.points, psi);
  const std::span<const Vec2> flank(outline.data() + spaceOutline_.trailingFlankBegin,
                                    spaceOutline_.trailingFlankEnd - spaceOutline_.trailingFlankBegin + 1);
  const std::vector<Vec2> tooth = otherToothInSpace(psi);
  return polylineDistance(flank, tooth);
}

double ToothSpaceSection::leadingGap(double psi) const {
  const std::vector<Vec2> outline = rotated(spaceOutline_.points, psi);
  const std::span<const Vec2> flank(outline.data() + spaceOutline_.leadingFlankBegin,
                                    spaceOutline_.leadingFlankEnd - spaceOutline_.leadingFlankBegin + 1);
  const std::vector<Vec2> tooth = otherToothInSpace(psi);
  return polylineDistance(flank, tooth);
}

double ToothSpaceSection::penetration(double psi) const {
  double worst = -1.0;
  const double ownToothCentre = psi + own_.halfPitchAngle();
  for (const Vec2& p : otherGear(psi)) {
    const double r = norm(p);
    if (r >= own_.tipRadius) continue;
    const double inside = own_.outlineRadius(std::atan2(p.y, p.x) - ownToothCentre) - r;
    worst = std::max(worst, inside);
  }
  return worst;
}

}  // namespace gp::pump::geometry
