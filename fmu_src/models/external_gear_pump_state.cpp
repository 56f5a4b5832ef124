#include "models/external_gear_pump_state.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace gp::models::egp {
namespace {

// The inputs and their rates in a fixed order: speed, inlet p, outlet p, inlet T, outlet T,
// inlet and outlet line impedance.
template <class Inputs, class F>
void forEachInput(Inputs& u, F&& f) {
  for (auto* x : {&u.shaftSpeed, &u.inletPressure, &u.outletPressure, &u.inletTemperature, &u.outletTemperature,
                  &u.inletImpedance, &u.outletImpedance})
    f(*x);
}
template <class Rates, class F>
void forEachRate(Rates& r, F&& f) {
  for (auto* x : {&r.shaftAcceleration, &r.inletPressure, &r.outletPressure, &r.inletTemperature,
                  &r.outletTemperature, &r.inletImpedance, &r.outletImpedance})
    f(*x);
}

}  // namespace

void writeSnapshot(fmi2::StateWriter& out, const pump::ExternalGearPump::Snapshot& s) {
  out.f64s(s.state);
  out.f64s(s.quadratures);
  const simulation::StepState& step = s.step;
  for (const double x : {step.time, step.shaftAngle, step.startTime, step.startAngle}) out.f64(x);
  forEachInput(step.inputs, [&](double x) { out.f64(x); });
  forEachRate(step.rates, [&](double x) { out.f64(x); });
  const simulation::RevolutionTracker::State t = step.tracker.state();
  for (const double x : {t.boundaryAngle, t.boundaryTime, t.direction}) out.f64(x);
  out.f64s(t.boundaryQ);
  simulation::forEachField(t.means, [&](const auto& x) {
    if constexpr (std::is_same_v<std::decay_t<decltype(x)>, int>)
      out.i32(x);
    else
      out.f64(x);
  });
}

pump::ExternalGearPump::Snapshot readSnapshot(fmi2::StateReader& in, std::size_t stateSize) {
  pump::ExternalGearPump::Snapshot s;
  s.state = in.f64s(stateSize, "the pump's state vector");
  s.quadratures = in.f64s(simulation::quadratureCount, "the pump's quadratures");
  simulation::StepState& step = s.step;
  step.time = in.f64();
  step.shaftAngle = in.f64();
  step.startTime = in.f64();
  step.startAngle = in.f64();
  forEachInput(step.inputs, [&](double& x) { x = in.f64(); });
  forEachRate(step.rates, [&](double& x) { x = in.f64(); });
  simulation::RevolutionTracker::State t;
  t.boundaryAngle = in.f64();
  t.boundaryTime = in.f64();
  t.direction = in.f64();
  const std::vector<double> q = in.f64s(simulation::quadratureCount, "the revolution tracker's quadratures");
  std::copy(q.begin(), q.end(), t.boundaryQ.begin());
  simulation::forEachField(t.means, [&](auto& x) {
    if constexpr (std::is_same_v<std::decay_t<decltype(x)>, int>)
      x = in.i32();
    else
      x = in.f64();
  });
  try {
    step.tracker.setState(t);
  } catch (const std::invalid_argument& e) {
    in.fail(std::string("the revolution tracker: ") + e.what());
  }
  return s;
}

}  // namespace gp::models::egp
