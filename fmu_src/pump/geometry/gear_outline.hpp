// Polygonal outline of a gear from its involute profile (involute_profile.hpp). The
// polygon vertices lie on the exact outline, so the polygon is inscribed: the involute
// flanks are convex, which keeps two meshing polygons from overlapping at contact.
#pragma once

#include <vector>

#include "pump/geometry/involute_profile.hpp"
#include "pump/geometry/planar.hpp"

namespace gp::pump::geometry {

struct OutlineResolution {
  int flankPoints = 60;    // per involute flank (uniform in roll angle, finer near the base)
  int tipLandPoints = 6;   // per half tip land
  int rootPoints = 16;     // per half root arc
};

// Outline of one tooth space, centred on the polar angle 0, from the centre of the tip of
// the trailing tooth (angle -pi/z) to the centre of the tip of the leading tooth (+pi/z),
// in order of increasing angle. The trailing tooth's front flank, from its tip corner to
// the root, is vertices [trailingFlankBegin, trailingFlankEnd]; the leading tooth's rear
// flank is the mirror image [leadingFlankBegin, leadingFlankEnd].
struct ToothSpaceOutline {
  std::vector<Vec2> points;
  int trailingFlankBegin = 0, trailingFlankEnd = 0;
  int leadingFlankBegin = 0, leadingFlankEnd = 0;
};
ToothSpaceOutline toothSpaceOutline(const ToothProfile& profile, const OutlineResolution& resolution);

// One tooth centred on the polar angle 0, from the middle of the root before it to the
// middle of the root after it (increasing angle).
std::vector<Vec2> toothOutline(const ToothProfile& profile, const OutlineResolution& resolution);

// The whole gear, counter-clockwise, with its tooth spaces centred at 2 pi k / z.
std::vector<Vec2> gearOutline(const ToothProfile& profile, const OutlineResolution& resolution);

}  // namespace gp::pump::geometry
