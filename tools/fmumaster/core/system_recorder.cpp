#include "core/system_recorder.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "core/recorder.hpp"

namespace fmumaster {

std::vector<Port> connectionSources(const System& system) {
  std::vector<Port> ports;
  for (const Connection& c : system.connections()) {
    if (std::find(ports.begin(), ports.end(), c.source) == ports.end()) ports.push_back(c.source);
  }
  return ports;
}

SystemRecorder::SystemRecorder(std::ostream& out, System& system, std::vector<Port> ports) : out_(out), system_(system) {
  out_ << "time";
  for (const Port& p : ports) {
    out_ << ',' << csvField(system_.portName(p));
    std::size_t b = 0;
    while (b < batches_.size() && batches_[b].component != p.component) ++b;
    if (b == batches_.size()) batches_.push_back({p.component, {}, {}, {}, {}});
    Batch& batch = batches_[b];
    const auto add = [&](std::vector<fmi2ValueReference>& list) {
      cells_.push_back({b, p.variable->type, list.size()});
      list.push_back(p.variable->valueReference);
    };
    switch (p.variable->type) {
      case VariableType::Real: add(batch.reals); break;
      case VariableType::Integer:
      case VariableType::Enumeration: add(batch.integers); break;
      case VariableType::Boolean: add(batch.booleans); break;
      case VariableType::String: add(batch.strings); break;
    }
  }
  out_ << '\n';
}

void SystemRecorder::communicationPoint(const double time) {
  std::vector<std::vector<fmi2Real>> reals(batches_.size());
  std::vector<std::vector<fmi2Integer>> integers(batches_.size());
  std::vector<std::vector<fmi2Boolean>> booleans(batches_.size());
  std::vector<std::vector<std::string>> strings(batches_.size());
  for (std::size_t b = 0; b < batches_.size(); ++b) {
    const Batch& batch = batches_[b];
    Component& c = system_.component(batch.component);
    reals[b].resize(batch.reals.size());
    integers[b].resize(batch.integers.size());
    booleans[b].resize(batch.booleans.size());
    c.call([&] {
      if (!batch.reals.empty()) c.slave().getReal(batch.reals, reals[b]);
      if (!batch.integers.empty()) c.slave().getInteger(batch.integers, integers[b]);
      if (!batch.booleans.empty()) c.slave().getBoolean(batch.booleans, booleans[b]);
      if (!batch.strings.empty()) strings[b] = c.slave().getString(batch.strings);
    });
  }
  std::string line = formatDouble(time);
  for (const Cell& cell : cells_) {
    line += ',';
    switch (cell.type) {
      case VariableType::Real: line += formatDouble(reals[cell.batch][cell.slot]); break;
      case VariableType::Integer:
      case VariableType::Enumeration: line += std::to_string(integers[cell.batch][cell.slot]); break;
      case VariableType::Boolean: line += booleans[cell.batch][cell.slot] != fmi2False ? '1' : '0'; break;
      case VariableType::String: line += csvField(strings[cell.batch][cell.slot]); break;
    }
  }
  line += '\n';
  out_ << line;
  if (!out_) throw Error("writing the output file failed");
  ++rows_;
}

void SystemRecorder::finished(double) { out_.flush(); }

}  // namespace fmumaster
