// fmumaster cosim, the numbers: two FirstOrderTest FMUs in feedback are the linear system
// x' = M x, x = (yA, yB), M = [[-1/tauA, kA/tauA], [kB/tauB, -1/tauB]], with the closed form
// x(t) = exp(M t) x(0); the coupling error of the fixed-step masters is first order in the
// communication step, the adaptive master keeps its tolerance with far fewer steps, its replay
// is bitwise identical, and an algebraic loop A.e -> B.u -> B.e -> A.u is refused or solved.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "core/cosim.hpp"
#include "core/ssp.hpp"
#include "core/step_log.hpp"
#include "core/system.hpp"
#include "core/system_graph.hpp"
#include "core/system_recorder.hpp"
#include "cosim_support.hpp"

namespace fmumaster::test {
namespace {

struct Lag {
  double tau, k, y0;
};

// exp(M t) x0 for the 2x2 matrix of two lags in feedback: with s = tr M / 2 and
// N = M - s I, N^2 = q I (q = s^2 - det M, Cayley-Hamilton), so exp(M t) = e^(s t) (C I + S N),
// C = cosh(sqrt(q) t), S = sinh(sqrt(q) t)/sqrt(q) (complex sqrt for q < 0: cos and sin).
std::array<double, 2> exact(const Lag& a, const Lag& b, const double t) {
  const double m00 = -1.0 / a.tau, m01 = a.k / a.tau, m10 = b.k / b.tau, m11 = -1.0 / b.tau;
  const double s = 0.5 * (m00 + m11);
  const std::complex<double> root = std::sqrt(std::complex<double>(s * s - (m00 * m11 - m01 * m10)));
  const double c = std::real(std::cosh(root * t));
  const double sn = std::abs(root) == 0.0 ? t : std::real(std::sinh(root * t) / root);
  const double e = std::exp(s * t);
  return {e * ((c + sn * (m00 - s)) * a.y0 + sn * m01 * b.y0), e * (sn * m10 * a.y0 + (c + sn * (m11 - s)) * b.y0)};
}

struct CosimRun {
  std::string csv;
  std::vector<std::vector<double>> rows;
  CosimStats stats;
  std::vector<AcceptedStep> steps;
};

CosimRun runSystem(const fs::path& file, const CosimSettings& settings, const std::vector<std::string>& outputs = {}) {
  const SystemFile sf = readSystemFile(file);
  System system(sf.system, {});
  const SystemGraph graph = analyseSystem(system);
  for (std::size_t i = 0; i < system.size(); ++i) {
    SlaveOptions o;
    o.instanceName = system.component(i).name();
    system.component(i).instantiate(std::move(o));
  }
  std::vector<Port> ports;
  for (const std::string& name : outputs) ports.push_back(system.findPort(name));
  if (outputs.empty()) ports = connectionSources(system);
  std::ostringstream csv;
  SystemRecorder recorder(csv, system, ports);
  CosimRun run;
  run.stats = runCosimulation(system, graph, settings, {&recorder}, &run.steps);
  run.csv = csv.str();
  std::string header = "time";
  for (const Port& p : ports) header += "," + system.portName(p);
  run.rows = numericRows(run.csv, header);
  return run;
}

// Max over the communication points of the error in yA and yB.
double maxError(const CosimRun& run, const Lag& a, const Lag& b) {
  double worst = 0.0;
  for (const auto& row : run.rows) {
    const auto x = exact(a, b, row[0]);
    worst = std::max({worst, std::abs(row[1] - x[0]), std::abs(row[2] - x[1])});
  }
  return worst;
}

class CosimNumerics : public CosimSandbox {
 protected:
  // A.y -> B.u, B.y -> A.u: a damped oscillation for kA kB < 0.
  fs::path feedback(const std::string& name, const Lag& a, const Lag& b, const double stop,
                    const std::string& fmu = "resources/FirstOrderTest.fmu") {
    const auto params = [](const Lag& l) {
      return Parameters{{"tau", formatNumber(l.tau)}, {"k", formatNumber(l.k)}, {"y0", formatNumber(l.y0)}};
    };
    return write(name, ssdDocument(lagComponent("A", params(a), fmu) + lagComponent("B", params(b), fmu),
                                   connection("A.y", "B.u") + connection("B.y", "A.u"),
                                   "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"" + formatNumber(stop) + "\"/>"));
  }
  static std::string formatNumber(const double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
  }
  static CosimSettings settings(const CosimAlgorithm algorithm, const double stop, const double step) {
    CosimSettings s;
    s.algorithm = algorithm;
    s.stopTime = stop;
    s.stepSize = step;
    return s;
  }

  const Lag a_{0.2, -2.0, 1.0};
  const Lag b_{0.5, 1.0, 0.0};
};

TEST_F(CosimNumerics, FixedStepCouplingErrorIsFirstOrderInTheStep) {
  const fs::path file = feedback("feedback.ssd", a_, b_, 2.0);
  for (const CosimAlgorithm algorithm : {CosimAlgorithm::jacobi, CosimAlgorithm::gaussSeidel}) {
    std::vector<double> errors;
    for (const double h : {0.02, 0.01, 0.005}) {
      const CosimRun run = runSystem(file, settings(algorithm, 2.0, h));
      EXPECT_EQ(run.stats.steps, std::llround(2.0 / h));
      errors.push_back(maxError(run, a_, b_));
    }
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
      const double order = std::log2(errors[i] / errors[i + 1]);
      std::printf("%s: max error %.4g -> %.4g, observed order %.3f\n", toString(algorithm), errors[i], errors[i + 1], order);
      EXPECT_GE(order, 0.8) << toString(algorithm);
      EXPECT_LE(order, 1.3) << toString(algorithm);
    }
    EXPECT_LT(errors.back(), 0.01) << toString(algorithm);
  }
}

TEST_F(CosimNumerics, JacobiOnThreadsIsBitwiseTheSame) {
  const fs::path file = feedback("feedback.ssd", a_, b_, 1.0);
  CosimSettings parallel = settings(CosimAlgorithm::jacobi, 1.0, 0.01);
  parallel.threads = 2;
  EXPECT_EQ(runSystem(file, parallel).csv, runSystem(file, settings(CosimAlgorithm::jacobi, 1.0, 0.01)).csv);
}

TEST_F(CosimNumerics, AdaptiveMeetsItsToleranceWithFewerStepsThanFixedSteps) {
  const fs::path file = feedback("feedback.ssd", a_, b_, 2.0);
  CosimSettings adaptive = settings(CosimAlgorithm::adaptive, 2.0, 0.01);
  adaptive.tolerance = 1e-4;
  const CosimRun run = runSystem(file, adaptive);
  const double error = maxError(run, a_, b_);
  const std::int64_t attempts = run.stats.steps + run.stats.rejectedSteps;
  // |y| <= 1 here, so the relative tolerance is also the absolute one.
  EXPECT_LE(error, adaptive.tolerance);
  EXPECT_EQ(run.stats.forcedSteps, 0);
  EXPECT_EQ(run.rows.back()[0], 2.0);
  // The smallest fixed Gauss-Seidel step (halving from 0.01) reaching the same error.
  double h = 0.01, fixedError = 0.0;
  std::int64_t fixedSteps = 0;
  for (; h > 1e-6; h /= 2.0) {
    const CosimRun fixed = runSystem(file, settings(CosimAlgorithm::gaussSeidel, 2.0, h));
    fixedError = maxError(fixed, a_, b_);
    fixedSteps = fixed.stats.steps;
    if (fixedError <= error) break;
  }
  std::printf("adaptive (tolerance 1e-4): max error %.3g, %lld steps + %lld rejected; gauss-seidel h = %.3g: max error "
              "%.3g, %lld steps\n",
              error, static_cast<long long>(run.stats.steps), static_cast<long long>(run.stats.rejectedSteps), h,
              fixedError, static_cast<long long>(fixedSteps));
  ASSERT_LE(fixedError, error) << "no fixed step down to 1e-6 reached the adaptive error";
  EXPECT_LT(attempts * 10, fixedSteps) << "adaptive " << attempts << " attempts, fixed " << fixedSteps << " steps";
  // A tighter tolerance gives a smaller error.
  adaptive.tolerance = 1e-5;
  EXPECT_LT(maxError(runSystem(file, adaptive), a_, b_), 1e-5);
}

// The adaptive run and its replay from the step log give the same CSV bitwise, with
// rejected steps in the middle of the run (so extrapolation from history is exercised and
// must use accepted values only), through the command line.
void expectReplayIdentical(const fs::path& file, const fs::path& dir, const std::string& tag) {
  const fs::path log = dir / (tag + "_steps.csv"), first = dir / (tag + "_adaptive.csv"), second = dir / (tag + "_replay.csv");
  CliRun run = cosim({file.string(), "--algorithm", "adaptive", "--tolerance", "1e-4", "--step", "0.2",
                      "--step-log", log.string(), "--output-file", first.string(), "--stats"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  const std::vector<AcceptedStep> steps = readStepLog(log);
  int rejectedLater = 0, rejectedTotal = 0;
  for (const AcceptedStep& s : steps) {
    rejectedTotal += s.rejected;
    if (s.time > 0.0) rejectedLater += s.rejected;
  }
  EXPECT_GE(rejectedLater, 2) << tag << ": too few rejections after the first step to test the replay";
  EXPECT_NE(run.err.find(std::to_string(rejectedTotal) + " rejected"), std::string::npos) << run.err;
  run = cosim({file.string(), "--step-sequence", log.string(), "--output-file", second.string(), "--stats",
               "--tolerance", "1"});  // no error control: the tolerance does not matter
  ASSERT_EQ(run.code, kExitOk) << run.err;
  EXPECT_NE(run.err.find("adaptive (replay), " + std::to_string(steps.size()) + " steps"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(" 0 rejected"), std::string::npos) << run.err;
  const std::string a = readFile(first), b = readFile(second);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << tag << ": the replay differs from the adaptive run";
  // A log replayed against another stop time is refused, not run.
  run = cosim({file.string(), "--step-sequence", log.string(), "--stop-time", "1"});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("the step sequence passes the stop time"), std::string::npos) << run.err;
}

TEST_F(CosimNumerics, AdaptiveRunIsBitwiseEqualToItsReplay) {
  const Lag a{1.0, -20.0, 1.0}, b{1.0, 1.0, 0.0};  // lightly damped: the controller rejects now and then
  // Slopes from the source's output derivatives (FirstOrderTest: maxOutputDerivativeOrder 1).
  expectReplayIdentical(feedback("derivatives.ssd", a, b, 5.0), dir_, "derivatives");
  // Slopes from the last two accepted values: the same FMU declaring no output derivatives.
  writeFirstOrderVariant(dir_ / "resources" / "NoDerivatives.fmu",
                         {{"maxOutputDerivativeOrder=\"1\"", "maxOutputDerivativeOrder=\"0\""}});
  expectReplayIdentical(feedback("history.ssd", a, b, 5.0, "resources/NoDerivatives.fmu"), dir_, "history");
}

class CosimLoops : public CosimNumerics {
 protected:
  // A.e -> B.u, B.e -> A.u with e = k u - y: an algebraic loop of gain kA kB.
  fs::path loop(const std::string& name, const double kA, const double kB) {
    return write(name, ssdDocument(lagComponent("A", {{"tau", "0.3"}, {"k", formatNumber(kA)}, {"y0", "1"}}) +
                                       lagComponent("B", {{"tau", "0.7"}, {"k", formatNumber(kB)}, {"y0", "-0.5"}}),
                                   connection("A.e", "B.u") + connection("B.e", "A.u"),
                                   "<ssd:DefaultExperiment stopTime=\"1\"/>"));
  }
};

TEST_F(CosimLoops, AlgebraicLoopIsRefusedNamingIt) {
  const CliRun run = cosim({loop("loop.ssd", 0.5, -0.8).string()});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("the system has 1 algebraic loop:\n  A.e -> B.u -> B.e -> A.u -> A.e\n"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("--solve-loops"), std::string::npos) << run.err;
}

TEST_F(CosimLoops, SolvedLoopSatisfiesItsAlgebraicEquationAtEveryPoint) {
  const double kA = 0.5, kB = -0.8, tolerance = 1e-10;
  const fs::path file = loop("loop.ssd", kA, kB);
  for (const char* algorithm : {"gauss-seidel", "jacobi"}) {
    const CliRun run = cosim({file.string(), "--solve-loops", "--algorithm", algorithm, "--tolerance", "1e-10",
                              "--stats", "--step", "0.01", "--output-variable", "A.y", "--output-variable", "B.y",
                              "--output-variable", "A.e", "--output-variable", "B.e"});
    ASSERT_EQ(run.code, kExitOk) << run.err;
    const auto rows = numericRows(run.out, "time,A.y,B.y,A.e,B.e");
    ASSERT_EQ(rows.size(), 101u);
    // uA = eB, uB = eA with e = k u - y: eA = -(kA yB + yA) / (1 - kA kB), eB likewise. The
    // fixed point stops when a pass changes a value by at most tolerance (1 + |value|); with
    // the contraction q = |kA kB| = 0.4 the remaining error is at most q / (1 - q) times
    // that, 4/3 tolerance for values below 1.
    double worst = 0.0;
    for (const auto& r : rows) {
      const double yA = r[1], yB = r[2], eA = r[3], eB = r[4];
      worst = std::max({worst, std::abs(eA + (kA * yB + yA) / (1 - kA * kB)), std::abs(eB + (kB * yA + yB) / (1 - kA * kB))});
    }
    std::printf("%s with --solve-loops: algebraic residual %.3g (tolerance %.0e)\n", algorithm, worst, tolerance);
    EXPECT_LE(worst, 4.0 / 3.0 * tolerance) << algorithm;
    EXPECT_NE(run.err.find(" 0 rejected, "), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find(" 0 loop iterations"), std::string::npos) << run.err;
  }
}

TEST_F(CosimLoops, DivergingLoopFailsWithAMessage) {
  const CliRun run = cosim({loop("gain.ssd", 2.0, -0.8).string(), "--solve-loops", "--max-loop-iterations", "20"});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("the algebraic loop A.e -> B.u -> B.e -> A.u -> A.e did not converge in 20 iterations at t = 0"),
            std::string::npos)
      << run.err;
}

TEST_F(CosimLoops, OutputWithoutDependenciesClosesALoopAndLoopsNeedFmuStates) {
  // MasterTest's y declared without a dependencies attribute: it depends on every input.
  FmuParts parts;
  const std::string noDependencies = "<Unknown index=\"3\" dependencies=\"\"/>";
  parts.description.replace(parts.description.find(noDependencies), noDependencies.size(), "<Unknown index=\"3\"/>");
  writeFixtureFmu(dir_ / "resources" / "MasterTest.fmu", parts);
  const std::string integrator = "<ssd:Component name=\"I\" source=\"resources/MasterTest.fmu\"><ssd:Connectors>" +
                                 realConnector("u", "input") + realConnector("y", "output") +
                                 "</ssd:Connectors></ssd:Component>";
  const fs::path file = write("stateless_loop.ssd", ssdDocument(lagComponent("A") + integrator,
                                                                connection("A.e", "I.u", "", " suppressUnitConversion=\"true\"") +
                                                                    connection("I.y", "A.u", "", " suppressUnitConversion=\"true\"")));
  CliRun run = cosim({file.string()});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("A.e -> I.u -> I.y -> A.u -> A.e"), std::string::npos) << run.err;
  run = cosim({file.string(), "--solve-loops"});
  EXPECT_EQ(run.code, kExitError);
  EXPECT_NE(run.err.find("needs fmi2GetFMUstate/fmi2SetFMUstate of every FMU in it, and component \"I\" (MasterTest.fmu) "
                         "does not declare canGetAndSetFMUstate"),
            std::string::npos)
      << run.err;
}

TEST_F(CosimNumerics, GaussSeidelOrderFollowsDirectFeedthrough) {
  // File order B, A, C; C.y -> A.u, A.e (feedthrough of A.u) -> B.u: C, then A, then B.
  const fs::path chain = write("chain.ssd", ssdDocument(lagComponent("B") + lagComponent("A") + lagComponent("C"),
                                                       connection("C.y", "A.u") + connection("A.e", "B.u")));
  SystemFile sf = readSystemFile(chain);
  System system(sf.system, {});
  SystemGraph graph = analyseSystem(system);
  ASSERT_EQ(graph.units.size(), 3u);
  EXPECT_EQ(system.component(graph.units[0].components[0]).name(), "C");
  EXPECT_EQ(system.component(graph.units[1].components[0]).name(), "A");
  EXPECT_EQ(system.component(graph.units[2].components[0]).name(), "B");
  EXPECT_TRUE(graph.loops.empty());
  // A cycle without a loop: A.y -> B.u, B.e -> A.u. B.e passes B's input straight on, so B
  // steps first and A takes its output at t_k+1; A.y, a state, is what B takes from t_k.
  const fs::path cycle = write("cycle.ssd", ssdDocument(lagComponent("A") + lagComponent("B"),
                                                       connection("A.y", "B.u") + connection("B.e", "A.u")));
  sf = readSystemFile(cycle);
  System cyclic(sf.system, {});
  graph = analyseSystem(cyclic);
  EXPECT_TRUE(graph.loops.empty());
  ASSERT_EQ(graph.units.size(), 2u);
  EXPECT_EQ(cyclic.component(graph.units[0].components[0]).name(), "B");
}

}  // namespace
}  // namespace fmumaster::test

namespace fmumaster::test {
namespace {

TEST_F(CosimNumerics, AdaptiveRetriesADiscardedStepSmallerThenNamesTheFailure) {
  // discardStep = true: FirstOrderTest's every fmi2DoStep returns fmi2Discard (its state
  // before the step kept). The adaptive master rolls back and quarters the step each time,
  // down to the minimum step, then fails saying so (a transient failure would pass).
  const std::string binding =
      "<ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"set\"><ssv:Parameters>"
      "<ssv:Parameter name=\"discardStep\"><ssv:Boolean value=\"true\"/></ssv:Parameter>"
      "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>";
  const std::string component =
      "<ssd:Component name=\"A\" source=\"resources/FirstOrderTest.fmu\"><ssd:Connectors>" +
      realConnector("u", "input") + realConnector("y", "output") +
      "<ssd:Connector name=\"discardStep\" kind=\"input\"><ssc:Boolean/></ssd:Connector>"
      "</ssd:Connectors><ssd:ParameterBindings>" + binding + "</ssd:ParameterBindings></ssd:Component>";
  const fs::path file = write("discard.ssd", ssdDocument(component, ""));
  const CliRun run = cosim({file.string(), "--algorithm", "adaptive", "--step", "0.01", "--min-step", "1e-4",
                            "--stop-time", "1"});
  EXPECT_EQ(run.code, kExitError);
  // 0.01 -> 0.0025 -> 6.25e-4 -> 1.5625e-4 -> 1e-4 (the minimum): four rollbacks, then the error.
  EXPECT_NE(run.err.find("fmi2Discard"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("rolled back and retried 4 times down to the minimum step 1e-04 s"), std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace fmumaster::test
