// The geometry preprocessor's output: per gear, angle tables for its reference tooth-space
// volume (TSV), and scalar derived geometry. Computed numerically from the tooth profile
// once per geometry (at fmi2ExitInitializationMode) and interpolated smoothly afterwards.
// The closed forms of PHYSICS.md are tests of this code, not its implementation.
#pragma once

#include <array>
#include <vector>

#include "pump/geometry/gear_pair.hpp"

namespace gp::pump {

// Derived scalar geometry of the pair (transverse section for helical gears).
struct DerivedGeometry {
  double transverseModule = 0;        // m_t = m_n / cos(beta)
  double transversePressureAngle = 0; // alpha_t
  double workingPressureAngle = 0;    // alpha_w
  double centreDistance = 0;          // a
  double basePitch = 0;               // p_b = pi m_t cos(alpha_t)
  double contactRatio = 0;            // transverse eps_alpha
  double overlapRatio = 0;            // eps_beta = b sin(beta) / (pi m_n)
  double displacement = 0;            // m3 per revolution of the drive shaft, from the tables
  std::array<double, 2> pitchRadius{};
  std::array<double, 2> baseRadius{};
  std::array<double, 2> tipRadius{};
  std::array<double, 2> rootRadius{};
  std::array<double, 2> workingPitchRadius{};
  std::array<double, 2> tipLandThickness{};   // arc length of the tooth tip land (tip seal length)
  std::array<double, 2> meanToothThickness{}; // mean tangential thickness between r_f and r_a
};

// One gear's reference TSV as a function of its position angle psi in [0, 2 pi).
// Sample k is at psi_k = 2 pi k / samples. Other TSVs of the gear are the same table
// shifted by 2 pi i / z.
struct ToothSpaceTable {
  std::vector<double> volume;                // V (m3)
  std::vector<double> dVolume_dPsi;          // dV/dpsi (m3/rad)
  std::vector<double> inletOpeningArea;      // direct opening to the inlet side (m2)
  std::vector<double> outletOpeningArea;     // direct opening to the outlet side (m2)
  std::vector<double> inletGrooveArea;       // through the inlet relief groove (m2)
  std::vector<double> outletGrooveArea;      // through the outlet relief groove (m2)
  // Fraction (0..1) of the face width over which the tooth that leads this TSV faces the
  // casing bore (the tip seal to the next TSV ahead is active there).
  std::vector<double> leadingTipSealFraction;
  // Pressure loads per unit pressure (multiply by the TSV pressure in Pa):
  std::vector<double> momentOnOwnGear;       // N.m/Pa about the own axis, + in own rotation sense
  std::vector<double> momentOnOtherGear;     // N.m/Pa about the other gear's axis, + in its rotation sense
  std::vector<double> forceOnOwnGearX;       // N/Pa in the global frame (projected area, m2)
  std::vector<double> forceOnOwnGearY;
  std::vector<double> forceOnOtherGearX;
  std::vector<double> forceOnOtherGearY;
  double psiOfMinimumVolume = 0;             // where the trapped volume is smallest
  double maximumVolume = 0;                  // V in the casing, m3
  double minimumVolume = 0;                  // m3
  int samples() const { return static_cast<int>(volume.size()); }
};

struct PumpGeometry {
  GearPairParameters parameters;
  DerivedGeometry derived;
  std::array<ToothSpaceTable, 2> toothSpace;  // [0] drive gear, [1] driven gear
  // Phase of each gear's reference TSV centre line at shaft angle 0 (psi of TSV 0).
  std::array<double, 2> phaseAtZeroShaftAngle{};
};

// Throws std::invalid_argument with a message naming the parameter for impossible input
// (undercut beyond the root, pointed teeth, contact ratio below 1, ...).
PumpGeometry computePumpGeometry(const GearPairParameters& parameters);

}  // namespace gp::pump
