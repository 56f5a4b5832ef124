// Every circuit the project ships (circuits/*.ssd, packaged by circuits/CMakeLists.txt into
// build/circuits/<name>/ and build/circuits/<name>.ssp): valid against the official SSP 1.0
// schema, packaged at all and unchanged, and its archive opens and builds as a system of
// its FMUs (every connector names a variable of the right causality and type, every
// connection and binding resolves, no bound name is ignored, every input connector is
// connected, no algebraic loop, the DefaultExperiment's step accepted), then runs its first
// 10 steps without a warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "circuit_system.hpp"
#include "core/cosim.hpp"
#include "core/ssp.hpp"
#include "core/system.hpp"
#include "core/system_graph.hpp"

namespace circuittest {
namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::istringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::vector<std::string> kNames = split(GP_CIRCUIT_NAMES);             // gp_add_circuit NAMEs
const std::vector<std::string> kSources = split(GP_CIRCUIT_SSD_SOURCES);     // their .ssd files, same order

TEST(ShippedCircuits, SchemaAvailable) {
  if (!schemaAvailable())
    GTEST_SKIP() << "no SSP 1.0 schema in " << SSP_SCHEMA_DIR << ": the circuits' .ssd files are not validated";
  // A document the schema must refuse (no version), so a validator accepting all fails here.
  EXPECT_NE(schemaErrors("<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/"
                         "SystemStructureDescription\" name=\"x\"><ssd:System name=\"s\"/>"
                         "</ssd:SystemStructureDescription>",
                         "no-version.ssd"),
            "");
}

// Every circuits/*.ssd is registered with gp_add_circuit (else it is shipped nowhere).
TEST(ShippedCircuits, EverySsdInCircuitsIsPackaged) {
  ASSERT_EQ(kNames.size(), kSources.size());
  ASSERT_FALSE(kNames.empty());
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(GP_CIRCUIT_SOURCE_DIR))
    if (entry.path().extension() == ".ssd") found.push_back(fs::canonical(entry.path()));
  EXPECT_EQ(found.size(), kSources.size());
  for (const fs::path& file : found) {
    const bool registered = std::any_of(kSources.begin(), kSources.end(),
                                        [&](const std::string& s) { return fs::canonical(s) == file; });
    EXPECT_TRUE(registered) << file << " is not packaged by gp_add_circuit in circuits/CMakeLists.txt";
  }
}

TEST(ShippedCircuits, SourcesAndStagedSsdsAreValidSsp10) {
  if (!schemaAvailable()) GTEST_SKIP() << "no SSP 1.0 schema in " << SSP_SCHEMA_DIR;
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    const std::string source = readFile(kSources[i]);
    EXPECT_EQ(schemaErrors(source, kSources[i]), "") << kSources[i];
    const fs::path staged = fs::path(GP_CIRCUIT_DIR) / kNames[i] / "SystemStructure.ssd";
    ASSERT_TRUE(fs::is_regular_file(staged)) << staged;
    EXPECT_EQ(readFile(staged), source) << staged << " is not a copy of " << kSources[i] << " (a stale build?)";
  }
}

// One circuit: an exception (the reader's or the master's Error naming file and line)
// fails the circuit, and the next is still tried.
void openBuildAndRun(const std::string& name) {
  const fs::path archive = fs::path(GP_CIRCUIT_DIR) / (name + ".ssp");
  const fmumaster::SystemFile sf = fmumaster::readSystemFile(archive);
  fmumaster::System system(sf.system, {});
  for (const std::string& w : system.warnings()) ADD_FAILURE() << w;
  EXPECT_GE(system.size(), 5u);
  // Every input connector is the end of a connection: a dangling input would keep its
  // start value silently (a typo or a forgotten connection).
  for (const fmumaster::SspComponent& c : sf.system.components) {
    for (const fmumaster::SspConnector& k : c.connectors) {
      if (k.kind != fmumaster::Causality::input) continue;
      const bool connected = std::any_of(sf.system.connections.begin(), sf.system.connections.end(), [&](const auto& x) {
        return x.endElement == c.name && x.endConnector == k.name;
      });
      EXPECT_TRUE(connected) << c.name << "." << k.name << " (" << k.where << ") is an unconnected input";
    }
  }
  const fmumaster::SystemGraph graph = fmumaster::analyseSystem(system);
  EXPECT_TRUE(graph.loops.empty());

  ASSERT_TRUE(sf.system.stepSize && sf.system.startTime && sf.system.stopTime) << "no DefaultExperiment with a step";
  fmumaster::CosimSettings settings;
  settings.startTime = *sf.system.startTime;
  settings.stopTime = *sf.system.stopTime;
  settings.stepSize = *sf.system.stepSize;
  fmumaster::checkCosimulation(system, graph, settings);  // throws naming what the settings cannot run

  for (std::size_t i = 0; i < system.size(); ++i) {
    fmumaster::SlaveOptions options;
    options.instanceName = system.component(i).name();
    system.component(i).instantiate(std::move(options));
  }
  settings.stopTime = settings.startTime + 10.0 * settings.stepSize;
  const fmumaster::CosimStats stats = fmumaster::runCosimulation(system, graph, settings, {});
  EXPECT_EQ(stats.steps, 10);
  for (std::size_t i = 0; i < system.size(); ++i)
    EXPECT_EQ(system.component(i).slave().warningCount(), 0) << system.component(i).name();
}

TEST(ShippedCircuits, ArchivesOpenBuildAndRunTenSteps) {
  for (const std::string& name : kNames) {
    SCOPED_TRACE(name);
    try {
      openBuildAndRun(name);
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace circuittest
