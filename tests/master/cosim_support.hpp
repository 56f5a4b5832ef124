// Helpers of the co-simulation tests: SSP 1.0 documents as text, systems of copies of the
// FirstOrderTest FMU (y' = (k u - y)/tau, e = k u - y) in a sandbox, and XSD validation of
// every SystemStructure.ssd and .ssv the tests write, against the official SSP 1.0 schemas
// when they are at hand (SSP_SCHEMA_DIR).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "check/xml_schema.hpp"
#include "cli/cli.hpp"
#include "core/archive.hpp"
#include "core/input_table.hpp"
#include "core/xml_util.hpp"
#include "test_support.hpp"

namespace fmumaster::test {

inline const char* const kSspNamespaces =
    R"(xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" )"
    R"(xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" )"
    R"(xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues")";

using Parameters = std::vector<std::pair<std::string, std::string>>;  // name, Real value

inline std::string realConnector(const std::string& name, const std::string& kind) {
  return "<ssd:Connector name=\"" + name + "\" kind=\"" + kind + "\"><ssc:Real/></ssd:Connector>";
}

inline std::string parameterSet(const Parameters& parameters, const std::string& extraNamespaces = "") {
  std::string text = "<ssv:ParameterSet version=\"1.0\" name=\"set\" " + extraNamespaces + "><ssv:Parameters>";
  for (const auto& [name, value] : parameters) {
    text += "<ssv:Parameter name=\"" + name + "\"><ssv:Real value=\"" + value + "\"/></ssv:Parameter>";
  }
  return text + "</ssv:Parameters></ssv:ParameterSet>";
}

inline std::string inlineBinding(const Parameters& parameters) {
  return "<ssd:ParameterBinding><ssd:ParameterValues>" + parameterSet(parameters) +
         "</ssd:ParameterValues></ssd:ParameterBinding>";
}

// A FirstOrderTest component with connectors u (input), y and e (outputs).
inline std::string lagComponent(const std::string& name, const Parameters& parameters = {},
                                const std::string& source = "resources/FirstOrderTest.fmu",
                                const std::string& extraBindings = "") {
  std::string text = "<ssd:Component name=\"" + name + "\" source=\"" + source + "\"><ssd:Connectors>" +
                     realConnector("u", "input") + realConnector("y", "output") + realConnector("e", "output") +
                     "</ssd:Connectors>";
  if (!parameters.empty() || !extraBindings.empty()) {
    text += "<ssd:ParameterBindings>" + (parameters.empty() ? "" : inlineBinding(parameters)) + extraBindings +
            "</ssd:ParameterBindings>";
  }
  return text + "</ssd:Component>";
}

inline std::string connection(const std::string& from, const std::string& to, const std::string& inner = "",
                              const std::string& attributes = "") {
  const auto split = [](const std::string& port) {
    const std::size_t dot = port.find('.');
    return std::make_pair(port.substr(0, dot), port.substr(dot + 1));
  };
  const auto [a, ca] = split(from);
  const auto [b, cb] = split(to);
  return "<ssd:Connection startElement=\"" + a + "\" startConnector=\"" + ca + "\" endElement=\"" + b +
         "\" endConnector=\"" + cb + "\"" + attributes + ">" + inner + "</ssd:Connection>";
}

// `beforeElements`: system Connectors or ParameterBindings; `afterConnections`: the rest,
// in the order of the schema.
inline std::string ssdDocument(const std::string& elements, const std::string& connections,
                               const std::string& defaultExperiment = "", const std::string& beforeElements = "",
                               const std::string& afterConnections = "") {
  std::string text = std::string("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription ") +
                     kSspNamespaces + " version=\"1.0\" name=\"test\">\n<ssd:System name=\"root\">" + beforeElements +
                     "\n<ssd:Elements>" + elements + "</ssd:Elements>\n";
  if (!connections.empty()) text += "<ssd:Connections>" + connections + "</ssd:Connections>\n";
  text += afterConnections + "</ssd:System>\n" + defaultExperiment + "</ssd:SystemStructureDescription>\n";
  return text;
}

// The official schemas, loaded once; null when SSP_SCHEMA_DIR lacks them.
inline const xml::Schema* sspSchema(const char* file) {
  static std::map<std::string, std::unique_ptr<xml::Schema>> schemas;
  auto [it, added] = schemas.try_emplace(file);
  const fs::path xsd = fs::path(SSP_SCHEMA_DIR) / file;
  if (added && fs::is_regular_file(xsd)) it->second = std::make_unique<xml::Schema>(xsd);
  return it->second.get();
}

inline void expectValid(const std::string& text, const char* schemaFile, const std::string& what) {
  const xml::Schema* schema = sspSchema(schemaFile);
  if (schema == nullptr) return;  // SspSchema.Available reports the skip
  const xml::DocPtr doc = xml::parse(text, what);
  std::string messages;
  for (const auto& m : schema->validate(doc.get())) messages += "\n  line " + std::to_string(m.line) + ": " + m.message;
  EXPECT_TRUE(messages.empty()) << what << " is not valid against " << schemaFile << ":" << messages << "\n" << text;
}

inline void writeSsd(const fs::path& file, const std::string& text) {
  expectValid(text, "SystemStructureDescription.xsd", file.filename().string());
  std::ofstream(file, std::ios::binary) << text;
}

inline void writeSsv(const fs::path& file, const Parameters& parameters) {
  const std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + parameterSet(parameters, kSspNamespaces) + "\n";
  expectValid(text, "SystemStructureParameterValues.xsd", file.filename().string());
  std::ofstream(file, std::ios::binary) << text;
}

// The FirstOrderTest FMU with edits to its modelDescription.xml (declaring fewer
// capabilities than the binary has is legitimate: the master then does not use them).
inline void writeFirstOrderVariant(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& edits) {
  const TempDir original = extractToTempDir(FIRST_ORDER_TEST_FMU);
  std::string description = readFile(original.path() / "modelDescription.xml");
  for (const auto& [from, to] : edits) {
    const std::size_t at = description.find(from);
    if (at == std::string::npos) throw std::runtime_error("no \"" + from + "\" in FirstOrderTest's description");
    description.replace(at, from.size(), to);
  }
  ZipWriter zip(file);
  zip.add("modelDescription.xml", description);
  zip.add("binaries/linux64/FirstOrderTest.so", readFile(original.path() / "binaries/linux64/FirstOrderTest.so"));
  zip.add("resources/fixture_info.txt", readFile(original.path() / "resources/fixture_info.txt"));
  zip.close();
}

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline CliRun cosim(std::vector<std::string> args) {
  args.insert(args.begin(), "cosim");
  std::ostringstream out, err;
  CliRun run;
  run.code = runCommandLine(args, out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

// Rows of a numeric CSV, the header checked.
inline std::vector<std::vector<double>> numericRows(const std::string& csv, const std::string& header) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, header);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& cell : splitCsvLine(line)) row.push_back(std::stod(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

// A sandbox folder with resources/FirstOrderTest.fmu, for systems of FirstOrderTest copies.
class CosimSandbox : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_ / "resources");
    fs::copy_file(FIRST_ORDER_TEST_FMU, dir_ / "resources" / "FirstOrderTest.fmu");
  }
  void TearDown() override { EXPECT_TRUE(box_.tmpIsEmpty()) << "temporary folders left behind"; }

  fs::path write(const std::string& name, const std::string& ssd) {
    const fs::path file = dir_ / name;
    writeSsd(file, ssd);
    return file;
  }

  Sandbox box_;
  fs::path dir_ = box_.root() / "system";
};

}  // namespace fmumaster::test
