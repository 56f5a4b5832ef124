// CSV of a co-simulation: "time,component.variable,..." then one row per communication
// point (after initialization and every accepted step), doubles in shortest round-trip form.
#pragma once

#include <ostream>
#include <vector>

#include "core/cosim.hpp"
#include "core/system.hpp"

namespace fmumaster {

// By default the source of every connection, once each, in connection order.
std::vector<Port> connectionSources(const System& system);

class SystemRecorder : public CosimObserver {
 public:
  // `out` and `system` must outlive the recorder.
  SystemRecorder(std::ostream& out, System& system, std::vector<Port> ports);

  void communicationPoint(double time) override;
  void finished(double time) override;
  std::size_t rowCount() const noexcept { return rows_; }

 private:
  // The ports of one component, grouped by getter so a row costs one call per type.
  struct Batch {
    std::size_t component = 0;
    std::vector<fmi2ValueReference> reals, integers, booleans, strings;
  };
  struct Cell {
    std::size_t batch = 0;
    VariableType type = VariableType::Real;
    std::size_t slot = 0;
  };

  std::ostream& out_;
  System& system_;
  std::vector<Batch> batches_;
  std::vector<Cell> cells_;
  std::size_t rows_ = 0;
};

}  // namespace fmumaster
