// A system of FMUs read from SSP 1.0 (System Structure and Parameterization): an .ssp archive
// with SystemStructure.ssd at its root, or a bare .ssd whose sources are relative to its
// folder. The supported subset (README "fmumaster cosim"): one ssd:System of FMU components
// with connectors, output -> input connections (optionally with ssc:LinearTransformation),
// parameter bindings (inline or .ssv parameter sets) and a DefaultExperiment; everything
// else that changes the meaning of the system is refused naming the element and file.
// Nothing here loads an FMU: the names are checked against the FMUs by core/system.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/archive.hpp"
#include "core/model_description.hpp"
#include "core/temp_dir.hpp"

namespace fmumaster {

struct SspParameter {
  std::string name;  // with the binding's prefix; for a system binding "component.variable"
  VariableType type = VariableType::Real;  // of the ssv element (ssv:Real, ssv:Integer, ...)
  std::string value;                       // as written (Enumeration: the item name)
  std::string unit;                        // ssv:Real unit, may be empty
  std::string where;                       // file:line of the ssv:Parameter
};

struct SspConnector {
  std::string name;
  Causality kind = Causality::input;        // input, output, parameter, calculatedParameter
  std::optional<VariableType> type;         // ssc:Real, ... when given
  std::string where;
};

struct SspComponent {
  std::string name;
  std::filesystem::path fmu;  // resolved, inside the system's folder
  std::vector<SspConnector> connectors;
  std::vector<SspParameter> parameters;  // in binding order: a later one overrides an earlier one
  std::string where;

  const SspConnector* findConnector(const std::string& connectorName) const noexcept;
};

struct SspLinearTransformation {
  double factor = 1.0;
  double offset = 0.0;
};

struct SspConnection {
  std::string startElement, startConnector, endElement, endConnector;
  std::optional<SspLinearTransformation> transformation;  // target = factor * source + offset
  bool suppressUnitConversion = false;
  std::string where;
};

struct SspSystem {
  std::string file;  // names the SSD in messages ("x.ssp:SystemStructure.ssd" or its path)
  std::string name;
  std::vector<SspComponent> components;
  std::vector<SspConnection> connections;
  // System-level bindings, names "component.variable"; they take precedence over the
  // components' own (SSP 1.0 sec. 5.3.4: higher levels win).
  std::vector<SspParameter> systemParameters;
  std::optional<double> startTime, stopTime;
  // Our annotation (type kStepAnnotation) on ssd:DefaultExperiment: the communication step.
  std::optional<double> stepSize;

  const SspComponent* findComponent(const std::string& componentName) const noexcept;
};

// <ssd:DefaultExperiment><ssd:Annotations><ssc:Annotation type="org.gearpump-fmu.fmumaster">
// <Experiment stepSize="..."/></ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>
inline constexpr const char* kStepAnnotation = "org.gearpump-fmu.fmumaster";

// A read system with the folder its files live in (the extracted archive for an .ssp).
struct SystemFile {
  std::optional<TempDir> extracted;
  std::filesystem::path folder;
  SspSystem system;
};

// Reads an .ssp (a zip archive, extracted with archive.hpp's safe extraction into a
// temporary folder that lives as long as the SystemFile) or an .ssd. Throws Error naming
// the file, line and element for anything malformed or unsupported.
SystemFile readSystemFile(const std::filesystem::path& file, const ExtractLimits& limits = {});

// The ssd parser alone: `text` is the SSD named `file` in messages, `folder` resolves its
// sources; `archive` names the .ssp it came from (only relative sources then), empty for a
// bare .ssd (file: URIs inside its folder allowed too).
SspSystem parseSystemStructure(const std::string& text, const std::string& file, const std::filesystem::path& folder,
                               const std::string& archive);

}  // namespace fmumaster
