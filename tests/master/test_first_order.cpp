// The master against the project's FirstOrderTest FMU: y' = (k*u - y)/tau, integrated
// exactly over each step with u held, so every recorded value has a closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "algorithm.hpp"
#include "cli.hpp"
#include "error.hpp"
#include "fmu.hpp"
#include "input_table.hpp"
#include "recorder.hpp"
#include "slave.hpp"

namespace fmumaster {
namespace {

std::vector<std::vector<double>> run(const std::vector<std::pair<std::string, std::string>>& starts,
                                     const std::string& inputCsv, double stop, double step) {
  const Fmu fmu(FIRST_ORDER_TEST_FMU);
  const ModelDescription& md = fmu.description();
  Slave slave(fmu, {});
  std::optional<InputTable> inputs;
  std::vector<InputBinding> bindings;
  if (!inputCsv.empty()) {
    std::istringstream in(inputCsv);
    inputs = InputTable::parse(in, "inputs");
    bindings = bindInputs(md, *inputs);
  }
  std::ostringstream csv;
  CsvRecorder recorder(csv, {md.findVariable("y"), md.findVariable("steps")});
  simulate(slave, resolveExperiment(md.defaultExperiment, 0.0, stop, step), resolveStartValues(md, starts),
           inputs ? &*inputs : nullptr, bindings, {&recorder});
  std::vector<std::vector<double>> rows;
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "time,y,steps");
  while (std::getline(lines, line)) {
    std::vector<double> row;
    for (const auto& cell : splitCsvLine(line)) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(FirstOrderTest, StepResponseMatchesClosedForm) {
  const auto rows = run({{"tau", "0.1"}, {"k", "2"}, {"u", "1"}}, "", 0.5, 0.01);
  ASSERT_EQ(rows.size(), 51u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = rows[i][0];
    EXPECT_DOUBLE_EQ(t, 0.01 * static_cast<double>(i));
    EXPECT_NEAR(rows[i][1], 2.0 * (1.0 - std::exp(-t / 0.1)), 1e-12) << "t = " << t;
    EXPECT_EQ(rows[i][2], static_cast<double>(i));
  }
}

TEST(FirstOrderTest, InputFileStepAndHold) {
  // u jumps 0 -> 1 at t = 0.1; hold freezes y from t = 0.2 on.
  const auto rows = run({{"tau", "0.1"}}, "time,u,hold\n0,0,false\n0.1,0,false\n0.1,1,false\n0.2,1,true\n", 0.3, 0.1);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1][1], 0.0);
  EXPECT_NEAR(rows[2][1], 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_EQ(rows[3][1], rows[2][1]);
}

TEST(FirstOrderTest, FailingStepReportsTheFmuMessage) {
  try {
    run({{"failAtStep", "3"}}, "", 1.0, 0.1);
    ADD_FAILURE() << "no error";
  } catch (const FmuError& e) {
    EXPECT_EQ(e.function(), "fmi2DoStep");
    EXPECT_GE(e.status(), fmi2Error);
    EXPECT_NE(e.lastLogMessage().find("fails on request"), std::string::npos) << e.what();
  }
}

TEST(FirstOrderTest, CliExitCodes) {
  std::ostringstream out, err;
  EXPECT_EQ(runCommandLine({"simulate", FIRST_ORDER_TEST_FMU, "--stop-time", "0.1"}, out, err), kExitOk) << err.str();
  EXPECT_EQ(runCommandLine({"simulate", FIRST_ORDER_TEST_FMU, "--start-value", "failAtStep", "2"}, out, err),
            kExitError);
  EXPECT_NE(err.str().find("fails on request"), std::string::npos) << err.str();
  EXPECT_EQ(runCommandLine({"simulate", FIRST_ORDER_TEST_FMU, "--output-variable", "nope"}, out, err), kExitError);
}

}  // namespace
}  // namespace fmumaster
