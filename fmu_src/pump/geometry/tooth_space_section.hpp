// One transverse section of a tooth-space volume (TSV) in the mesh: its area, the pressure
// loads on both gears and the narrowest passages out of it, as functions of the position
// angle psi of the TSV centre line (gear_pair.hpp conventions).
//
// Section frame: the own gear at the origin turning counter-clockwise, psi = polar angle;
// the other gear at (a, 0) turning clockwise, a point at its position angle psi' lies at
// (a - R cos psi', R sin psi'). For the drive gear this is the global frame; for the driven
// gear it is the global frame mirrored about x = a/2 (x -> a - x), in which the two gears
// swap roles and the same code applies.
//
// Kinematics (single-flank mesh with backlash): with the TSV of the own gear at psi, the
// other gear has a tooth centred at psi' = (z_own / z_other) psi + otherPhase (otherPhase 0
// would centre it in this space at psi = 0, the backlash shared by both flanks; the drive
// gear's section uses otherPhase < 0, the driven gear lagging so that its rear flanks touch
// the drive gear's front flanks, and the driven gear's section the opposite).
//
// TSV region (per unit face width): the angular sector between the centre lines of the two
// teeth bounding the space, inside the own casing bore (radius r_a + tip clearance, also
// beyond the sealing arc), on the own side of the dividing polyline D (bottom bore cusp ->
// start of the path of contact -> its end -> top bore cusp, own side = left, smaller x;
// beyond the cusps the radical line of the bores) and outside both gear solids:
//     A = |sector & bore & own side| - |own solid & sector & own side|
//         - |other solid & sector & own side|,
// the other solid lying inside the own bore on the own side (D lies in the overlap of the
// bores). The sectors of both gears and the two sides tile the fluid inside the bores
// exactly, so the TSVs of both gears conserve volume with the solids. D passes through
// every flank contact point and is normal to both flanks there; each flank beyond its
// contact point lies on the far side of the line of action from its own centre (involute
// convexity), so the crevices on either side of a contact go to the TSVs of the chambers
// they belong to and no TSV holds fluid of two chambers (separated by a contact). The
// own side is non-convex; it is handled as horizontal bands, each convex.
// The three areas are exact for the polygons of gear_outline.hpp and the analytic first
// term; the result is C1 in psi.
#pragma once

#include <array>
#include <vector>

#include "pump/geometry/gear_outline.hpp"
#include "pump/geometry/gear_pair_geometry.hpp"
#include "pump/geometry/involute_profile.hpp"
#include "pump/geometry/planar.hpp"

namespace gp::pump::geometry {

struct SectionLoads {
  // Per unit pressure and unit face width, section frame.
  double momentOnOwn = 0;    // about the own centre, + counter-clockwise (own rotation sense)
  double momentOnOther = 0;  // about the other centre, + clockwise (its rotation sense)
  Vec2 forceOnOwn;
  Vec2 forceOnOther;
};

class ToothSpaceSection {
 public:
  // dividing: D in this section frame, bottom to top (the global polyline of
  // GearPairGeometry for the drive gear, mirrored x -> a - x for the driven gear).
  ToothSpaceSection(const ToothProfile& own, const ToothProfile& other, double centreDistance, double ownBoreRadius,
                    double otherBoreRadius, double otherPhase, const std::array<Vec2, kDividingPoints>& dividing,
                    const OutlineResolution& resolution = {});

  double area(double psi) const;  // m2
  SectionLoads loads(double psi) const;
  // Narrowest distance between the front flank of the trailing tooth (from its tip corner
  // to the root) and the other gear's tooth in this space (the channel towards the outlet
  // side before the drive-side contact closes it), and the mirror image for the leading
  // tooth's rear flank (towards the inlet side).
  double trailingGap(double psi) const;
  double leadingGap(double psi) const;
  // Largest penetration of the other gear's outline vertices into the own exact outline.
  double penetration(double psi) const;

  // Outside |psi| < meshHalfWidth() the region neither reaches the radical line nor the
  // other gear: its area is casingArea() and its loads rotate rigidly with psi.
  double meshHalfWidth() const { return meshHalfWidth_; }
  double casingArea() const { return casingArea_; }
  double dividingLine() const { return dividingLine_; }  // x of the bore cusps (radical line)

 private:
  std::vector<Vec2> otherGear(double psi) const;          // closed, counter-clockwise
  std::vector<Vec2> otherToothInSpace(double psi) const;  // open chain
  double sectorBoreArea(double from, double to) const;    // |sector & bore & own side|
  double ownSideArea(const std::vector<Vec2>& polygon) const;  // |polygon & own side|
  template <class F>
  void forOwnSideSegment(Vec2 a, Vec2 b, F&& f) const;  // f(a', b') for each piece on the own side

  ToothProfile own_, other_;
  double centreDistance_, ownBore_;
  double ratio_;  // z_own / z_other
  double otherPhase_;
  std::array<std::vector<HalfPlane>, kDividingPoints + 1> bands_;  // own side = union of these convex pieces
  struct PolarSegment {
    double from, to, normalAngle, distance;  // r(phi) = distance / cos(phi - normalAngle)
  };
  std::array<PolarSegment, kDividingPoints - 1> polar_{};
  double maxDividingX_ = 0, minDividingX_ = 0;
  int fanSpaces_ = 0;  // other-gear spaces either side of the line of centres used (otherGear)
  double dividingLine_, cuspAngle_, meshHalfWidth_, casingArea_;
  ToothSpaceOutline spaceOutline_;
  std::vector<Vec2> ownSolidSector_;  // origin + space outline: own solid inside the sector
  std::vector<Vec2> otherOutline_;    // other gear, its own frame, spaces at 2 pi k / z
  std::vector<Vec2> otherTooth_;      // other gear tooth centred at 0, its own frame
};

}  // namespace gp::pump::geometry
