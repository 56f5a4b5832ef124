// FMU states of a set of components (fmi2GetFMUstate), restored on a rollback
// (fmi2SetFMUstate) and freed with the set. Only for FMUs with canGetAndSetFMUstate.
#pragma once

#include <cstddef>
#include <vector>

#include "core/system.hpp"

namespace fmumaster {

class FmuStates {
 public:
  FmuStates(System& system, std::vector<std::size_t> components);
  ~FmuStates();
  FmuStates(const FmuStates&) = delete;
  FmuStates& operator=(const FmuStates&) = delete;

  void restore();

 private:
  void release() noexcept;

  System& system_;
  std::vector<std::size_t> components_;
  std::vector<fmi2FMUstate> states_;
};

}  // namespace fmumaster
