// Flow connections of a tooth-space volume (TSV) to the port sides, one transverse section
// at a time, per unit face width, and the relief-groove timing (whole face width).
//
// Direct opening of a section (documented simplification):
//  - Casing: the mouth of the TSV is the arc of the tip circle between the tip corners of
//    its two teeth, [psi - pi/z + eta_a, psi + pi/z - eta_a]. Its width open to the outlet
//    (inlet) side is r_a times the measure of the part of the mouth on the outlet (inlet)
//    arc, the arc between the end (start) of the casing sealing arc and the line of
//    centres. Arc ends are smoothed by a smoothstep over kCasingEdgeSmoothing, so the width
//    grows smoothly from 0 as the leading tooth tip leaves the bore, up to the full mouth.
//  - Mesh: before the drive-side contact on the trailing tooth's front flank begins, the
//    passage towards the outlet narrows to the gap between that flank (tip corner
//    included) and the other gear's tooth entering the space; the opening is the smaller
//    of the casing width and that gap. From the start of that contact the direct opening
//    to the outlet is 0. Mirror image for the inlet: 0 until the coast-side contact on the
//    leading tooth's rear flank ends, then the smaller of the casing width and the gap
//    between that flank and the other gear's tooth. Between the two the TSV is trapped
//    (double-flank contact at zero backlash) and only the relief grooves connect it.
#pragma once

#include "pump/geometry/involute_profile.hpp"

namespace gp::pump::geometry {

// Smoothing of the sealing-arc ends and of the line of centres (1 deg).
inline constexpr double kCasingEdgeSmoothing = 0.0174533;

// C1 smoothstep from 0 (x <= edge - width/2) to 1 (x >= edge + width/2).
double smoothRise(double x, double edge, double width);
// Integral of smoothRise over [from, to].
double smoothRiseIntegral(double from, double to, double edge, double width);

// Open widths of the mouth through the casing (m per unit face width), psi in any range.
double casingOutletWidth(const ToothProfile& gear, double psi, double sealEnd);
double casingInletWidth(const ToothProfile& gear, double psi, double sealStart);
// Fraction of the leading tooth's tip land inside the sealing arc (0..1).
double leadingTipSealFraction(const ToothProfile& gear, double psi, double sealStart, double sealEnd);

}  // namespace gp::pump::geometry
