// Angle tables of one transverse section of a gear's reference TSV, per unit face width,
// in the section frame of tooth_space_section.hpp, sampled at psi_k = 2 pi k / n.
#pragma once

#include <vector>

#include "pump/geometry/gear_pair.hpp"
#include "pump/geometry/gear_pair_geometry.hpp"

namespace gp::pump::geometry {

struct SectionTable {
  std::vector<double> area, dArea_dPsi;           // m2, m2/rad
  std::vector<double> outletOpening, inletOpening;  // direct openings, m (set by the table assembly)
  std::vector<double> casingOutlet, casingInlet;   // open mouth widths through the casing, m
  // Narrowest gaps (m) between the trailing tooth's front flank / the leading tooth's rear
  // flank and the other gear's tooth in this space (kFarGap where not evaluated, outside
  // the mesh). With the single-flank mesh one of them is the drive contact (closes to 0),
  // the other the coast-side backlash gap (never closes).
  std::vector<double> trailingGap, leadingGap;
  std::vector<double> tipSeal;                    // 0..1
  std::vector<double> momentOwn, momentOther;     // m2 (N.m per Pa per m of face width)
  std::vector<double> forceOwnX, forceOwnY, forceOtherX, forceOtherY;  // m
  double meshHalfWidth = 0;
  // Numerical cross-check of the contact ratio: the angle over which the trailing tooth's
  // front flank touches the other gear, times z / (2 pi) (0 when the flanks never touch).
  double meshContactRatio = 0;
};

// gear = 0 (drive) or 1 (driven) as the own gear. Throws std::invalid_argument on
// interference found numerically (the other outline entering the own solid).
SectionTable sampleSection(const GearPairParameters& parameters, const GearPairGeometry& pair, int gear);

// Equal gears (z1 = z2, x1 = x2): the driven gear's section at psi is the drive gear's at
// -psi reflected about the line of centres (y -> -y): areas equal, dA/dpsi, moments and y
// forces change sign, trailing and leading gaps swap. Casing widths and the tip seal are
// not symmetric (sealing arc) and are evaluated directly.
SectionTable reflectedTwin(const SectionTable& drive, const GearPairParameters& parameters,
                           const GearPairGeometry& pair);

inline constexpr double kFarGap = 1.0;  // m: no narrow gap here

}  // namespace gp::pump::geometry
