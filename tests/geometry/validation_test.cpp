// Impossible inputs throw std::invalid_argument naming the parameter.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "pump/geometry/tooth_space_tables.hpp"

namespace gp::pump {
namespace {

void expectRejected(const std::function<void(GearPairParameters&)>& edit, const std::string& name) {
  GearPairParameters p;
  edit(p);
  try {
    (void)computePumpGeometry(p);
    ADD_FAILURE() << "accepted, expected a complaint about " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(Validation, RejectsImpossibleGeometryNamingTheParameter) {
  expectRejected([](auto& p) { p.teeth1 = 4; }, "teeth1");
  expectRejected([](auto& p) { p.teeth2 = 3; }, "teeth2");
  expectRejected([](auto& p) { p.normalModule = 0; }, "normalModule");
  expectRejected([](auto& p) { p.faceWidth = -1e-3; }, "faceWidth");
  // Pointed teeth: large shift with the full addendum.
  expectRejected([](auto& p) { p.profileShift1 = p.profileShift2 = 1.2; p.addendumCoefficient = 1.0; }, "profileShift1");
  // Contact ratio below 1: very short teeth.
  expectRejected([](auto& p) { p.addendumCoefficient = 0.5; }, "addendumCoefficient");
  // Interference: unshifted 11-tooth gears at 20 deg cut below the base circle.
  expectRejected([](auto& p) { p.profileShift1 = p.profileShift2 = 0.0; p.addendumCoefficient = 1.0; }, "profileShift1");
  expectRejected([](auto& p) { p.centreDistance = 0.02; }, "centreDistance");
  expectRejected([](auto& p) { p.casingSealStart = 4.0; }, "casingSealStart");
  expectRejected([](auto& p) { p.casingSealEnd = 3.0; }, "casingSealEnd");
  expectRejected([](auto& p) { p.tipClearance = -1e-6; }, "tipClearance");
  expectRejected([](auto& p) { p.tableSamples = 10; }, "tableSamples");
  expectRejected([](auto& p) { p.circumferentialBacklash = -1e-6; }, "circumferentialBacklash");
  expectRejected([](auto& p) { p.circumferentialBacklash = 0.5e-3; }, "circumferentialBacklash");
}

TEST(Validation, AcceptsBacklashFromALargerCentreDistance) {
  GearPairParameters p;
  const PumpGeometry zeroBacklash = computePumpGeometry(p);
  p.centreDistance = zeroBacklash.derived.centreDistance + 20e-6;
  const PumpGeometry g = computePumpGeometry(p);
  EXPECT_GT(g.derived.workingPressureAngle, zeroBacklash.derived.workingPressureAngle);
  EXPECT_LT(g.derived.contactRatio, zeroBacklash.derived.contactRatio);
}

}  // namespace
}  // namespace gp::pump
