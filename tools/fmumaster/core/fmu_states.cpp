#include "core/fmu_states.hpp"

namespace fmumaster {

FmuStates::FmuStates(System& system, std::vector<std::size_t> components)
    : system_(system), components_(std::move(components)), states_(components_.size(), nullptr) {
  try {
    for (std::size_t i = 0; i < components_.size(); ++i) {
      Component& c = system_.component(components_[i]);
      c.call([&] { c.slave().getFMUstate(states_[i]); });
    }
  } catch (...) {
    release();  // the destructor does not run for a half-built object
    throw;
  }
}

FmuStates::~FmuStates() { release(); }

void FmuStates::release() noexcept {
  for (std::size_t i = 0; i < components_.size(); ++i) {
    if (states_[i] != nullptr) {
      Component& c = system_.component(components_[i]);
      c.call([&]() noexcept { c.slave().freeFMUstate(states_[i]); });
    }
  }
}

void FmuStates::restore() {
  for (std::size_t i = 0; i < components_.size(); ++i) {
    Component& c = system_.component(components_[i]);
    c.call([&] { c.slave().setFMUstate(states_[i]); });
  }
}

}  // namespace fmumaster
