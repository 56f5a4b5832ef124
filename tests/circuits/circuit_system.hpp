// Circuits as SSP 1.0 systems written as text into a temporary folder beside copies of the
// built FMUs (resources/<id>.fmu), run in-process through fmumaster's core API; and the
// official SSP 1.0 schema (SSP_SCHEMA_DIR) to validate the documents against, when present.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/cosim.hpp"
#include "core/temp_dir.hpp"

namespace circuittest {

namespace fs = std::filesystem;

struct Binding {
  std::string name;
  std::string value;            // as written in the .ssd
  std::string type = "Real";    // ssv:Real, ssv:Boolean, ...
};

struct CircuitComponent {
  std::string name;
  std::string fmu;  // model identifier: resources/<fmu>.fmu
  std::vector<std::pair<std::string, std::string>> connectors;  // name, kind (input, output)
  std::vector<Binding> bindings;
};

// "a.x" -> "b.y": an output of component a to an input of component b.
struct CircuitConnection {
  std::string from, to;
};

// The SystemStructure.ssd text of one system of these components and connections.
std::string ssdText(const std::string& name, const std::vector<CircuitComponent>& components,
                    const std::vector<CircuitConnection>& connections);

// Validation against ${SSP_SCHEMA_DIR}/SystemStructureDescription.xsd: "" when valid, else the
// schema's messages. schemaAvailable() says whether the schema is there at all.
bool schemaAvailable();
std::string schemaErrors(const std::string& ssd, const std::string& what);

// Values of "component.variable" Reals at every communication point (after initialization
// and every step).
struct Trajectory {
  std::vector<double> time;
  std::map<std::string, std::vector<double>> values;
  fmumaster::CosimStats stats;
  const std::vector<double>& operator[](const std::string& port) const { return values.at(port); }
};

// A temporary folder holding resources/<id>.fmu copies of the FMUs in GP_FMU_DIR.
class CircuitFolder {
 public:
  explicit CircuitFolder(const std::vector<std::string>& fmus);
  // Writes the system as <folder>/<file> (asserting it valid against the schema when the
  // schema is there) and returns its path.
  fs::path write(const std::string& file, const std::string& ssd) const;
  const fs::path& path() const { return dir_.path(); }

 private:
  fmumaster::TempDir dir_;
};

// Opens the system, instantiates every component, runs it with `settings` (parameters
// overridden by `overrides`: "component.variable", value, as fmumaster cosim --parameter)
// and records `ports`.
Trajectory cosimulate(const fs::path& system, const fmumaster::CosimSettings& settings,
                      const std::vector<std::string>& ports,
                      const std::vector<std::pair<std::string, std::string>>& overrides = {});

}  // namespace circuittest
