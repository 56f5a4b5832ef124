// fmumaster cosim, the system file: what of SSP 1.0 is read and applied (parameter
// bindings inline and from .ssv files, LinearTransformation, DefaultExperiment, .ssp
// archives), and what is refused with a message naming it (unknown names, nested systems,
// sources leaving the folder, hostile archives, wrong causalities).
#include <gtest/gtest.h>

#include <cmath>

#include "core/fmu.hpp"
#include "core/ssp.hpp"
#include "core/system.hpp"
#include "cosim_support.hpp"

namespace fmumaster::test {
namespace {

using CosimSsp = CosimSandbox;

// MasterTest's y is in m, FirstOrderTest's u and y are unitless.
const std::string kSuppress = " suppressUnitConversion=\"true\"";

// The system's file must be refused with a message holding every one of `parts`.
void expectRefused(const fs::path& file, const std::vector<std::string>& parts, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{file.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliRun run = cosim(args);
  EXPECT_EQ(run.code, kExitError) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("fmumaster: error: "), std::string::npos) << run.err;
  for (const std::string& part : parts) EXPECT_NE(run.err.find(part), std::string::npos) << "no \"" << part << "\" in\n" << run.err;
}

TEST(SspSchema, Available) {
  if (sspSchema("SystemStructureDescription.xsd") == nullptr) {
    GTEST_SKIP() << "no SSP 1.0 schemas in " << SSP_SCHEMA_DIR
                 << ": the SSD and SSV files the tests write are not validated";
  }
  // A document the schema must refuse, so a validator that accepts everything fails here.
  const xml::DocPtr doc = xml::parse(std::string("<ssd:SystemStructureDescription ") + kSspNamespaces +
                                         " name=\"x\"><ssd:System name=\"s\"/></ssd:SystemStructureDescription>",
                                     "no-version.ssd");
  EXPECT_FALSE(sspSchema("SystemStructureDescription.xsd")->validate(doc.get()).empty()) << "version is required";
}

TEST_F(CosimSsp, InlineAndSsvBindingsAreAppliedAndParameterOptionsWin) {
  writeSsv(dir_ / "b.ssv", {{"tau", "0.25"}, {"k", "3"}});
  const std::string b = "<ssd:Component name=\"B\" source=\"resources/FirstOrderTest.fmu\"><ssd:Connectors>" +
                        realConnector("u", "input") + realConnector("y", "output") +
                        "</ssd:Connectors><ssd:ParameterBindings>"
                        "<ssd:ParameterBinding source=\"b.ssv\"/>"
                        "</ssd:ParameterBindings></ssd:Component>";
  const fs::path file =
      write("bind.ssd", ssdDocument(lagComponent("A", {{"tau", "0.5"}, {"y0", "2"}}) + b,
                                    connection("A.y", "B.u") + connection("B.y", "A.u"),
                                    "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"0.1\"/>"));
  CliRun run = cosim({file.string(), "--output-variable", "A.tau", "--output-variable", "A.y0", "--output-variable",
                      "B.tau", "--output-variable", "B.k", "--output-variable", "A.y"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  auto rows = numericRows(run.out, "time,A.tau,A.y0,B.tau,B.k,A.y");
  ASSERT_EQ(rows.size(), 501u);  // (stop - start) / 500 by default
  EXPECT_EQ(rows.back()[0], 0.1);
  EXPECT_EQ(rows[0], (std::vector<double>{0.0, 0.5, 2.0, 0.25, 3.0, 2.0}));
  run = cosim({file.string(), "--parameter", "A.tau", "0.125", "--parameter", "B.k", "-1", "--output-variable", "A.tau",
               "--output-variable", "B.k", "--step", "0.05"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  rows = numericRows(run.out, "time,A.tau,B.k");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2], (std::vector<double>{0.1, 0.125, -1.0}));
}

TEST_F(CosimSsp, SystemBindingsTakePrecedenceAndUnknownNamesAreIgnoredWithAWarning) {
  const std::string systemBinding = "<ssd:ParameterBindings>" + inlineBinding({{"A.k", "4"}, {"A.nothing", "1"}}) +
                                    "</ssd:ParameterBindings>";
  const fs::path file = write("system.ssd", ssdDocument(lagComponent("A", {{"k", "2"}, {"gain", "7"}}), "", "",
                                                        systemBinding));
  const CliRun run = cosim({file.string(), "--output-variable", "A.k", "--stop-time", "0.01", "--step", "0.01"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  EXPECT_EQ(numericRows(run.out, "time,A.k")[1], (std::vector<double>{0.01, 4.0}));
  EXPECT_NE(run.err.find("parameter \"gain\" names no variable of component \"A\": ignored"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("\"A.nothing\" names no variable of the system: ignored"), std::string::npos) << run.err;
}

TEST_F(CosimSsp, LinearTransformationIsAppliedAndDefaultExperimentAnnotationGivesTheStep) {
  const std::string experiment =
      "<ssd:DefaultExperiment startTime=\"0.5\" stopTime=\"1\"><ssd:Annotations>"
      "<ssc:Annotation type=\"org.gearpump-fmu.fmumaster\"><Experiment stepSize=\"0.1\"/></ssc:Annotation>"
      "</ssd:Annotations></ssd:DefaultExperiment>";
  const fs::path file = write(
      "transform.ssd",
      ssdDocument(lagComponent("A", {{"y0", "1"}, {"tau", "0.3"}}) + lagComponent("B"),
                  connection("A.y", "B.u", "<ssc:LinearTransformation factor=\"2\" offset=\"1\"/>"), experiment));
  const CliRun run = cosim({file.string(), "--output-variable", "A.y", "--output-variable", "B.u"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  const auto rows = numericRows(run.out, "time,A.y,B.u");
  ASSERT_EQ(rows.size(), 6u);  // 0.5, 0.6, ..., 1.0
  EXPECT_EQ(rows[0][0], 0.5);
  EXPECT_EQ(rows[5][0], 1.0);
  for (const auto& row : rows) {
    EXPECT_DOUBLE_EQ(row[2], 2.0 * row[1] + 1.0) << "t = " << row[0];
    // A alone: y = exp(-(t - 0.5)/tau), exact per step for a constant input 0.
    EXPECT_NEAR(row[1], std::exp(-(row[0] - 0.5) / 0.3), 1e-14) << "t = " << row[0];
  }
}

TEST_F(CosimSsp, SspArchiveWithFmusInResourcesRuns) {
  const fs::path ssp = box_.root() / "feedback.ssp";
  const std::string ssd = ssdDocument(lagComponent("A", {{"y0", "1"}}) + lagComponent("B"),
                                      connection("A.y", "B.u") + connection("B.y", "A.u"),
                                      "<ssd:DefaultExperiment stopTime=\"0.2\"/>");
  expectValid(ssd, "SystemStructureDescription.xsd", "feedback.ssp:SystemStructure.ssd");
  ZipWriter zip(ssp);
  zip.add("SystemStructure.ssd", ssd);
  zip.add("resources/FirstOrderTest.fmu", readFile(FIRST_ORDER_TEST_FMU));
  zip.close();
  const CliRun run = cosim({ssp.string(), "--step", "0.1", "--algorithm", "jacobi"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  const auto rows = numericRows(run.out, "time,A.y,B.y");  // every connection's start side
  ASSERT_EQ(rows.size(), 3u);
  // Jacobi, first step: A decays from 1 with u = B.y(0) = 0; B holds u = A.y(0) = 1.
  EXPECT_NEAR(rows[1][1], std::exp(-0.1), 1e-15);
  EXPECT_NEAR(rows[1][2], 1.0 - std::exp(-0.1), 1e-15);
}

TEST_F(CosimSsp, UnknownConnectorNameIsRefusedNamingIt) {
  const std::string a = "<ssd:Component name=\"A\" source=\"resources/FirstOrderTest.fmu\"><ssd:Connectors>" +
                        realConnector("uu", "input") + "</ssd:Connectors></ssd:Component>";
  expectRefused(write("unknown.ssd", ssdDocument(a, "")),
                {"unknown.ssd:", "connector \"A.uu\" names no variable of the FMU FirstOrderTest.fmu"});
  // A connection to a connector the component does not declare.
  expectRefused(write("undeclared.ssd", ssdDocument(lagComponent("A") + lagComponent("B"), connection("A.y", "B.hold"))),
                {"undeclared.ssd:", "\"B.hold\", which component \"B\" does not declare"});
}

TEST_F(CosimSsp, WrongDirectionsKindsAndDoubleConnectionsAreRefused) {
  expectRefused(write("from_input.ssd", ssdDocument(lagComponent("A") + lagComponent("B"), connection("A.u", "B.u"))),
                {"connection A.u -> B.u starts at a connector of kind input"});
  expectRefused(write("into_output.ssd", ssdDocument(lagComponent("A") + lagComponent("B"), connection("A.y", "B.e"))),
                {"connection A.y -> B.e ends at a connector of kind output"});
  const std::string lying = "<ssd:Component name=\"A\" source=\"resources/FirstOrderTest.fmu\"><ssd:Connectors>" +
                            realConnector("y", "input") + "</ssd:Connectors></ssd:Component>";
  expectRefused(write("kind.ssd", ssdDocument(lying, "")),
                {"connector \"A.y\" has kind input but the FMU's variable has causality output"});
  expectRefused(write("twice.ssd", ssdDocument(lagComponent("A") + lagComponent("B") + lagComponent("C"),
                                               connection("A.y", "C.u") + connection("B.y", "C.u"))),
                {"the input C.u is connected twice (also from A.y)"});
}

TEST_F(CosimSsp, NestedSystemsAndOtherUnsupportedElementsAreRefused) {
  const std::string nested = "<ssd:System name=\"inner\"><ssd:Elements>" + lagComponent("B") + "</ssd:Elements></ssd:System>";
  expectRefused(write("nested.ssd", ssdDocument(lagComponent("A") + nested, "")),
                {"nested.ssd:", "nested ssd:System \"inner\" is not supported"});
  expectRefused(write("dictionary.ssd",
                      ssdDocument(lagComponent("A"), "", "", "",
                                  "<ssd:SignalDictionaries><ssd:SignalDictionary name=\"d\"/></ssd:SignalDictionaries>")),
                {"ssd:SignalDictionaries are not supported"});
  expectRefused(write("connectors.ssd", ssdDocument(lagComponent("A"), "", "",
                                                    "<ssd:Connectors>" + realConnector("x", "input") + "</ssd:Connectors>")),
                {"connectors of the system itself are not supported"});
  const std::string mapping =
      "<ssd:ParameterBinding>" "<ssd:ParameterValues>" + parameterSet({{"k", "1"}}) +
      "</ssd:ParameterValues><ssd:ParameterMapping/></ssd:ParameterBinding>";
  expectRefused(write("mapping.ssd", ssdDocument(lagComponent("A", {}, "resources/FirstOrderTest.fmu", mapping), "")),
                {"ssd:ParameterMapping is not supported"});
  const std::string subSystem = "<ssd:Component name=\"S\" type=\"application/x-ssp-definition\" source=\"resources/FirstOrderTest.fmu\"/>";
  expectRefused(write("type.ssd", ssdDocument(subSystem, "")),
                {"component \"S\" has type \"application/x-ssp-definition\": only FMUs"});
  expectRefused(write("mapped.ssd", ssdDocument(lagComponent("A") + lagComponent("B"),
                                                connection("A.y", "B.u",
                                                           "<ssc:BooleanMappingTransformation>"
                                                           "<ssc:MapEntry source=\"true\" target=\"false\"/>"
                                                           "</ssc:BooleanMappingTransformation>"))),
                {"ssc:BooleanMappingTransformation is not supported"});
}

TEST_F(CosimSsp, SourcesMustStayInsideTheFolder) {
  fs::copy_file(FIRST_ORDER_TEST_FMU, box_.root() / "FirstOrderTest.fmu");
  expectRefused(write("dotdot.ssd", ssdDocument(lagComponent("A", {}, "../FirstOrderTest.fmu"), "")),
                {"source \"../FirstOrderTest.fmu\"", "\"..\" component"});
  const std::string absolute = (box_.root() / "FirstOrderTest.fmu").string();
  expectRefused(write("absolute.ssd", ssdDocument(lagComponent("A", {}, absolute), "")), {"absolute path"});
  expectRefused(write("http.ssd", ssdDocument(lagComponent("A", {}, "http://example.com/x.fmu"), "")),
                {"URI scheme \"http:\" is not supported"});
  expectRefused(write("uri_outside.ssd", ssdDocument(lagComponent("A", {}, "file://" + absolute), "")),
                {"lies outside the folder of the system file"});
  fs::create_symlink(box_.root() / "FirstOrderTest.fmu", dir_ / "link.fmu");
  expectRefused(write("link.ssd", ssdDocument(lagComponent("A", {}, "link.fmu"), "")),
                {"lies outside the folder of the system file"});
  // A file: URI inside the folder is fine for a bare .ssd.
  const std::string inside = fileUri(fs::absolute(dir_ / "resources" / "FirstOrderTest.fmu"));
  const CliRun run = cosim({write("uri.ssd", ssdDocument(lagComponent("A"), "")).string(), "--stop-time", "0.01",
                            "--step", "0.01", "--output-variable", "A.y"});
  EXPECT_EQ(run.code, kExitOk) << run.err;
  const CliRun viaUri = cosim({write("uri_inside.ssd", ssdDocument(lagComponent("A", {}, inside), "")).string(),
                               "--stop-time", "0.01", "--step", "0.01", "--output-variable", "A.y"});
  EXPECT_EQ(viaUri.code, kExitOk) << viaUri.err;
}

TEST_F(CosimSsp, HostileArchiveIsRefusedAndNothingIsWrittenOutside) {
  const fs::path ssp = box_.root() / "hostile.ssp";
  const std::string ssd = ssdDocument(lagComponent("A"), "");
  expectValid(ssd, "SystemStructureDescription.xsd", "hostile.ssp:SystemStructure.ssd");
  ZipWriter zip(ssp);
  zip.add("SystemStructure.ssd", ssd);
  zip.add("resources/FirstOrderTest.fmu", readFile(FIRST_ORDER_TEST_FMU));
  zip.add("../evil.txt", "escaped");
  zip.close();
  expectRefused(ssp, {"hostile.ssp: entry \"../evil.txt\" refused", "path traversal"});
  EXPECT_FALSE(fs::exists(box_.root() / "evil.txt"));
  EXPECT_FALSE(fs::exists(box_.tmp() / ".." / "evil.txt"));
  // In an archive even a file: URI is refused: only relative references make sense there.
  const fs::path uri = box_.root() / "uri.ssp";
  const std::string uriSsd = ssdDocument(lagComponent("A", {}, "file:///resources/FirstOrderTest.fmu"), "");
  expectValid(uriSsd, "SystemStructureDescription.xsd", "uri.ssp:SystemStructure.ssd");
  ZipWriter second(uri);
  second.add("SystemStructure.ssd", uriSsd);
  second.add("resources/FirstOrderTest.fmu", readFile(FIRST_ORDER_TEST_FMU));
  second.close();
  expectRefused(uri, {"URI scheme \"file:\" is not supported (relative paths only, inside the archive)"});
  const fs::path empty = box_.root() / "empty.ssp";
  ZipWriter third(empty);
  third.add("resources/FirstOrderTest.fmu", readFile(FIRST_ORDER_TEST_FMU));
  third.close();
  expectRefused(empty, {"no SystemStructure.ssd at the root of the archive"});
}

TEST_F(CosimSsp, BindingsOfVariablesThatCannotBeSetAreRefused) {
  expectRefused(write("calculated.ssd", ssdDocument(lagComponent("A", {{"omega_c", "2"}}), "")),
                {"A.omega_c cannot be set before initialization: it is a calculated parameter"});
  expectRefused(write("output.ssd", ssdDocument(lagComponent("A", {{"y", "2"}}), "")),
                {"A.y cannot be set before initialization: its initial value is calculated"});
  expectRefused(write("text.ssd", ssdDocument(lagComponent("A", {{"failAtStep", "2"}}), "")),
                {"A.failAtStep is of type Integer, the parameter gives a Real value"});
  expectRefused(write("plain.ssd", ssdDocument(lagComponent("A"), "")), {"\"A.nope\" names no variable"},
                {"--parameter", "A.nope", "1"});
  expectRefused(write("plain2.ssd", ssdDocument(lagComponent("A"), "")), {"value \"x\" for Real variable \"tau\""},
                {"--parameter", "A.tau", "x"});
}

TEST_F(CosimSsp, DifferentUnitsAreRefusedUnlessConversionIsSuppressed) {
  writeFixtureFmu(dir_ / "resources" / "MasterTest.fmu");
  const std::string integrator = "<ssd:Component name=\"I\" source=\"resources/MasterTest.fmu\"><ssd:Connectors>" +
                                 realConnector("u", "input") + realConnector("y", "output") +
                                 "</ssd:Connectors></ssd:Component>";
  expectRefused(write("units.ssd", ssdDocument(lagComponent("A") + integrator, connection("I.y", "A.u"))),
                {"units.ssd:", "connection I.y -> A.u joins m to 1: unit conversion is not supported"});
}

// Not SSDs (the reader goes by content, not by name): the .ssd files the tests write are valid.
TEST_F(CosimSsp, WrongRootsAndVersionsAreRefused) {
  std::ofstream(dir_ / "fmi.xml") << "<fmiModelDescription fmiVersion=\"2.0\"/>";
  expectRefused(dir_ / "fmi.xml", {"the root element is fmiModelDescription, not ssd:SystemStructureDescription"});
  std::string v2 = ssdDocument(lagComponent("A"), "");
  v2.replace(v2.find(" version=\"1.0\" name"), 14, " version=\"2.0\"");
  std::ofstream(dir_ / "v2.xml") << v2;
  expectRefused(dir_ / "v2.xml", {"SSP version \"2.0\" is not supported"});
  std::ofstream(dir_ / "broken.xml") << "<ssd:SystemStructureDescription";
  expectRefused(dir_ / "broken.xml", {"broken.xml:", "invalid XML"});
  expectRefused(dir_ / "missing.xml", {"missing.xml: no such file"});
}

TEST_F(CosimSsp, AdaptiveNeedsFmuStatesOfEveryComponent) {
  writeFixtureFmu(dir_ / "resources" / "MasterTest.fmu");
  const std::string integrator = "<ssd:Component name=\"I\" source=\"resources/MasterTest.fmu\"><ssd:Connectors>" +
                                 realConnector("u", "input") + realConnector("y", "output") +
                                 "</ssd:Connectors></ssd:Component>";
  const fs::path file = write("stateless.ssd", ssdDocument(lagComponent("A") + integrator,
                                                           connection("A.y", "I.u", "", kSuppress) +
                                                               connection("I.y", "A.u", "", kSuppress)));
  expectRefused(file, {"--algorithm adaptive rolls rejected steps back",
                       "component \"I\" (MasterTest.fmu) does not declare canGetAndSetFMUstate"},
                {"--algorithm", "adaptive"});
  // Fixed steps need no state: the integrator y' = k u of MasterTest with A in feedback runs.
  const CliRun run = cosim({file.string(), "--stop-time", "0.1", "--step", "0.05"});
  EXPECT_EQ(run.code, kExitOk) << run.err;
}

TEST_F(CosimSsp, FmuFailuresNameTheComponentAndAreKeptApartFromCallerMistakes) {
  const fs::path file = write("failing.ssd", ssdDocument(lagComponent("A") + lagComponent("B", {}, "resources/FirstOrderTest.fmu",
                                                          "<ssd:ParameterBinding><ssd:ParameterValues>"
                                                          "<ssv:ParameterSet version=\"1.0\" name=\"f\"><ssv:Parameters>"
                                                          "<ssv:Parameter name=\"failAtStep\"><ssv:Integer value=\"3\"/></ssv:Parameter>"
                                                          "</ssv:Parameters></ssv:ParameterSet>"
                                                          "</ssd:ParameterValues></ssd:ParameterBinding>"),
                                                      connection("A.y", "B.u")));
  CliRun run = cosim({file.string(), "--step", "0.1"});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("fmumaster: FMU failure: component \"B\" (FirstOrderTest.fmu) at t = 0.2: fmi2DoStep returned "
                         "fmi2Error; last FMU log message: "),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("step 3 fails on request"), std::string::npos) << run.err;
  run = cosim({file.string(), "--algorithm", "euler"});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("fmumaster: error: --algorithm: \"euler\" is not one of"), std::string::npos) << run.err;
  run = cosim({file.string(), "--step", "-1"});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("fmumaster: error: the communication step -1 must be a positive number"), std::string::npos)
      << run.err;
  run = cosim({file.string(), "--output-variable", "C.y"});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("\"C.y\" names no component of the system"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace fmumaster::test
