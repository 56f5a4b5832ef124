#include "circuit_system.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>

#include "check/xml_schema.hpp"
#include "core/ssp.hpp"
#include "core/system.hpp"
#include "core/system_graph.hpp"
#include "core/xml_util.hpp"

namespace circuittest {

namespace {

std::string connector(const std::string& name, const std::string& kind) {
  return "<ssd:Connector name=\"" + name + "\" kind=\"" + kind + "\"><ssc:Real/></ssd:Connector>";
}

std::string component(const CircuitComponent& c) {
  std::string text = "<ssd:Component name=\"" + c.name + "\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/" +
                     c.fmu + ".fmu\"><ssd:Connectors>";
  for (const auto& [name, kind] : c.connectors) text += connector(name, kind);
  text += "</ssd:Connectors>";
  if (!c.bindings.empty()) {
    text += "<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"" +
            c.name + "\"><ssv:Parameters>";
    for (const Binding& b : c.bindings)
      text += "<ssv:Parameter name=\"" + b.name + "\"><ssv:" + b.type + " value=\"" + b.value + "\"/></ssv:Parameter>";
    text += "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>";
  }
  return text + "</ssd:Component>";
}

std::pair<std::string, std::string> splitPort(const std::string& port) {
  const std::size_t dot = port.find('.');
  return {port.substr(0, dot), port.substr(dot + 1)};
}

// The official schema, loaded once per process; null when SSP_SCHEMA_DIR lacks it.
const fmumaster::xml::Schema* schema() {
  static const std::unique_ptr<fmumaster::xml::Schema> loaded = [] {
    const fs::path xsd = fs::path(SSP_SCHEMA_DIR) / "SystemStructureDescription.xsd";
    return fs::is_regular_file(xsd) ? std::make_unique<fmumaster::xml::Schema>(xsd) : nullptr;
  }();
  return loaded.get();
}

// Records the ports' values at every communication point.
class Sampler final : public fmumaster::CosimObserver {
 public:
  Sampler(fmumaster::System& system, const std::vector<std::string>& names, Trajectory& out)
      : system_(system), out_(out) {
    for (const std::string& name : names) {
      ports_.push_back(system.findPort(name));
      out_.values[name];
    }
    names_ = names;
  }
  void communicationPoint(double time) override {
    out_.time.push_back(time);
    for (std::size_t i = 0; i < ports_.size(); ++i) {
      const fmumaster::Port& port = ports_[i];
      const fmi2ValueReference vr = port.variable->valueReference;
      double value = 0.0;
      system_.component(port.component).slave().getReal({&vr, 1}, {&value, 1});
      out_.values[names_[i]].push_back(value);
    }
  }

 private:
  fmumaster::System& system_;
  Trajectory& out_;
  std::vector<fmumaster::Port> ports_;
  std::vector<std::string> names_;
};

}  // namespace

std::string ssdText(const std::string& name, const std::vector<CircuitComponent>& components,
                    const std::vector<CircuitConnection>& connections) {
  std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription version=\"1.0\" name=\"" + name +
      "\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\""
      " xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\""
      " xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\">\n"
      "<ssd:System name=\"" + name + "\"><ssd:Elements>\n";
  for (const CircuitComponent& c : components) text += component(c) + "\n";
  text += "</ssd:Elements><ssd:Connections>\n";
  for (const CircuitConnection& c : connections) {
    const auto [a, ca] = splitPort(c.from);
    const auto [b, cb] = splitPort(c.to);
    text += "<ssd:Connection startElement=\"" + a + "\" startConnector=\"" + ca + "\" endElement=\"" + b +
            "\" endConnector=\"" + cb + "\"/>\n";
  }
  return text + "</ssd:Connections></ssd:System>\n</ssd:SystemStructureDescription>\n";
}

bool schemaAvailable() { return schema() != nullptr; }

std::string schemaErrors(const std::string& ssd, const std::string& what) {
  if (!schemaAvailable()) return "";
  const fmumaster::xml::DocPtr doc = fmumaster::xml::parse(ssd, what);
  std::string messages;
  for (const auto& m : schema()->validate(doc.get())) messages += "\n  line " + std::to_string(m.line) + ": " + m.message;
  return messages;
}

CircuitFolder::CircuitFolder(const std::vector<std::string>& fmus) : dir_("circuit-cosim-test-") {
  fs::create_directories(dir_.path() / "resources");
  for (const std::string& id : fmus)
    fs::copy_file(fs::path(GP_FMU_DIR) / (id + ".fmu"), dir_.path() / "resources" / (id + ".fmu"));
}

fs::path CircuitFolder::write(const std::string& file, const std::string& ssd) const {
  EXPECT_EQ(schemaErrors(ssd, file), "") << file << " is not valid SSP 1.0:\n" << ssd;
  const fs::path path = dir_.path() / file;
  std::ofstream(path, std::ios::binary) << ssd;
  return path;
}

Trajectory cosimulate(const fs::path& file, const fmumaster::CosimSettings& settings,
                      const std::vector<std::string>& ports,
                      const std::vector<std::pair<std::string, std::string>>& overrides) {
  const fmumaster::SystemFile sf = fmumaster::readSystemFile(file);
  fmumaster::System system(sf.system, overrides);
  EXPECT_TRUE(system.warnings().empty()) << system.warnings().front();
  const fmumaster::SystemGraph graph = fmumaster::analyseSystem(system);
  for (std::size_t i = 0; i < system.size(); ++i) {
    fmumaster::SlaveOptions options;
    options.instanceName = system.component(i).name();
    system.component(i).instantiate(std::move(options));
  }
  Trajectory trajectory;
  Sampler sampler(system, ports, trajectory);
  trajectory.stats = fmumaster::runCosimulation(system, graph, settings, {&sampler});
  return trajectory;
}

}  // namespace circuittest
