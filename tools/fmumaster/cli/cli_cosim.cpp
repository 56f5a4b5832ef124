// fmumaster cosim: reads the system (SSP), builds it from its FMUs, runs the chosen master
// algorithm and writes the CSV, the step log and the statistics.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <sstream>

#include "cli/cli.hpp"
#include "core/cosim.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/recorder.hpp"
#include "core/ssp.hpp"
#include "core/step_log.hpp"
#include "core/system.hpp"
#include "core/system_graph.hpp"
#include "core/system_recorder.hpp"

namespace fmumaster {
namespace {

CosimAlgorithm parseAlgorithm(const std::string& name) {
  if (name == "jacobi") return CosimAlgorithm::jacobi;
  if (name == "gauss-seidel") return CosimAlgorithm::gaussSeidel;
  if (name == "adaptive") return CosimAlgorithm::adaptive;
  throw Error("--algorithm: \"" + name + "\" is not one of jacobi, gauss-seidel, adaptive");
}

int parseCount(const std::string& option, const std::string& text, const int least) {
  const double value = parseNumberArgument(option, text);
  if (value != static_cast<double>(static_cast<int>(value)) || value < least || value > 1e6) {
    throw Error(option + ": \"" + text + "\" is not a whole number from " + std::to_string(least));
  }
  return static_cast<int>(value);
}

// The progress bar is drawn per communication point; it does not look at the slave.
class ProgressObserver : public CosimObserver {
 public:
  ProgressObserver(ProgressBar& bar, Slave& any) : bar_(bar), any_(any) {}
  void communicationPoint(const double time) override { bar_.stepComplete(any_, time); }
  void finished(const double time) override { bar_.simulationEnded(time); }

 private:
  ProgressBar& bar_;
  Slave& any_;
};

CosimSettings settingsFor(const CosimCommandOptions& o, const SspSystem& ssp) {
  CosimSettings s;
  s.algorithm = o.algorithm ? parseAlgorithm(*o.algorithm)
                            : (!o.stepSequence.empty() ? CosimAlgorithm::adaptive : CosimAlgorithm::gaussSeidel);
  s.startTime = o.startTime ? *o.startTime : ssp.startTime.value_or(0.0);
  s.stopTime = o.stopTime ? *o.stopTime : ssp.stopTime.value_or(s.startTime + 1.0);
  s.stepSize = o.step ? *o.step : ssp.stepSize.value_or((s.stopTime - s.startTime) / 500.0);
  s.tolerance = o.tolerance;
  s.minStep = o.minStep.value_or(0.0);
  s.maxStep = o.maxStep.value_or(0.0);
  s.solveLoops = o.solveLoops;
  s.maxLoopIterations = o.maxLoopIterations;
  s.threads = o.threads;
  if (!o.stepLog.empty() && s.algorithm != CosimAlgorithm::adaptive) {
    throw Error("--step-log records the steps of --algorithm adaptive");
  }
  if (!o.stepSequence.empty()) s.replay = readStepLog(o.stepSequence);
  return s;
}

void printStats(std::ostream& err, const System& system, const CosimSettings& settings, const CosimStats& stats) {
  std::ostringstream text;
  text << std::setprecision(4);
  text << "fmumaster cosim: " << toString(settings.algorithm) << (settings.replay ? " (replay)" : "") << ", "
       << stats.steps << " steps (" << stats.smallestStep << " to " << stats.largestStep << " s), " << stats.rejectedSteps << " rejected, " << stats.rollbacks << " rollbacks, " << stats.loopIterations
       << " loop iterations";
  if (stats.forcedSteps > 0) text << ", " << stats.forcedSteps << " forced at the minimum step";
  text << ", wall time " << stats.wallSeconds << " s\n";
  text << "  component                       doStep calls   in doStep [s]   in FMI calls [s]\n";
  for (std::size_t i = 0; i < system.size(); ++i) {
    const Component& c = system.component(i);
    text << "  " << std::left << std::setw(30) << c.name() << std::right << std::setw(13) << c.timing().doStepCalls
         << std::setw(16) << c.timing().doStepSeconds << std::setw(19) << c.timing().totalSeconds << '\n';
  }
  err << text.str();
}

}  // namespace

CosimCommandOptions parseCosimArguments(const std::vector<std::string>& args) {
  CosimCommandOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](const int count = 1) -> const std::string& {
      if (i + static_cast<std::size_t>(count) >= args.size()) {
        throw Error(a + " needs " + (count == 1 ? "a value" : std::to_string(count) + " values"));
      }
      return args[++i];
    };
    if (a == "--algorithm") {
      o.algorithm = value();
      parseAlgorithm(*o.algorithm);
    } else if (a == "--start-time") {
      o.startTime = parseNumberArgument(a, value());
    } else if (a == "--stop-time") {
      o.stopTime = parseNumberArgument(a, value());
    } else if (a == "--step") {
      o.step = parseNumberArgument(a, value());
    } else if (a == "--tolerance") {
      o.tolerance = parseNumberArgument(a, value());
    } else if (a == "--min-step") {
      o.minStep = parseNumberArgument(a, value());
    } else if (a == "--max-step") {
      o.maxStep = parseNumberArgument(a, value());
    } else if (a == "--solve-loops") {
      o.solveLoops = true;
    } else if (a == "--max-loop-iterations") {
      o.maxLoopIterations = parseCount(a, value(), 1);
    } else if (a == "--threads") {
      o.threads = static_cast<unsigned>(parseCount(a, value(), 1));
    } else if (a == "--parameter") {
      const std::string& name = value(2);
      o.parameters.emplace_back(name, args[++i]);
    } else if (a == "--output-variable") {
      o.outputVariables.push_back(value());
    } else if (a == "--output-file") {
      o.outputFile = value();
    } else if (a == "--step-log") {
      o.stepLog = value();
    } else if (a == "--step-sequence") {
      o.stepSequence = value();
    } else if (a == "--stats") {
      o.stats = true;
    } else if (a == "--logging-on") {
      o.loggingOn = true;
    } else if (a.starts_with("-")) {
      throw Error("unknown option " + a + " (see fmumaster --help)");
    } else if (o.system.empty()) {
      o.system = a;
    } else {
      throw Error("more than one system given: " + o.system + " and " + a);
    }
  }
  if (o.system.empty()) throw Error("cosim needs a system file, .ssp or .ssd (see fmumaster --help)");
  if (!o.stepLog.empty() && !o.stepSequence.empty()) throw Error("--step-log and --step-sequence exclude each other");
  return o;
}

int runCosim(const CosimCommandOptions& options, std::ostream& out, std::ostream& err) {
  std::mutex logMutex;  // the Jacobi steps log from several threads; outlives the slaves
  // Everything the user wrote is checked before a binary is loaded.
  const SystemFile file = readSystemFile(options.system);
  System system(file.system, options.parameters);
  for (const std::string& w : system.warnings()) err << "fmumaster: warning: " << w << '\n';
  const SystemGraph graph = analyseSystem(system);
  const CosimSettings settings = settingsFor(options, file.system);
  std::vector<Port> ports;
  for (const std::string& name : options.outputVariables) ports.push_back(system.findPort(name));
  if (options.outputVariables.empty()) ports = connectionSources(system);
  checkCosimulation(system, graph, settings);
  std::ofstream csvFile;
  if (!options.outputFile.empty()) {
    csvFile.open(options.outputFile, std::ios::out | std::ios::trunc);
    if (!csvFile) throw Error("cannot write the output file " + options.outputFile);
  }
  std::ostream& csv = options.outputFile.empty() ? out : csvFile;

  for (std::size_t i = 0; i < system.size(); ++i) {
    SlaveOptions slaveOptions;
    slaveOptions.instanceName = system.component(i).name();
    slaveOptions.loggingOn = options.loggingOn;
    slaveOptions.logSink = [&](const LogMessage& m) {
      const std::lock_guard lock(logMutex);
      err << '[' << statusName(m.status) << "] [" << m.category << "] " << m.instance << ": " << m.message << '\n';
    };
    try {
      system.component(i).instantiate(std::move(slaveOptions));
    } catch (const ComponentError& e) {
      err << "fmumaster: FMU failure: " << e.what() << '\n';
      return kExitError;
    }
  }
  SystemRecorder recorder(csv, system, ports);
  ProgressBar bar(settings.startTime, settings.stopTime);
  ProgressObserver progress(bar, system.component(0).slave());
  std::vector<AcceptedStep> steps;
  CosimStats stats;
  try {
    stats = runCosimulation(system, graph, settings, {&recorder, &progress}, options.stepLog.empty() ? nullptr : &steps);
  } catch (const ComponentError& e) {
    bar.simulationEnded(settings.startTime);
    csv.flush();
    err << "fmumaster: FMU failure: " << e.what() << '\n';
    return kExitError;
  } catch (const Error&) {
    bar.simulationEnded(settings.startTime);
    csv.flush();
    throw;
  }
  if (!options.stepLog.empty()) {
    std::ofstream log(options.stepLog, std::ios::out | std::ios::trunc);
    if (!log) throw Error("cannot write the step log " + options.stepLog);
    writeStepLog(log, steps);
  }
  if (stats.terminatedByFmu) err << "fmumaster: an FMU ended the simulation at t = " << formatDouble(stats.endTime) << '\n';
  if (stats.forcedSteps > 0) {
    err << "fmumaster: warning: " << stats.forcedSteps << " steps exceeded the tolerance at the minimum step "
        << "(--min-step) and were accepted anyway\n";
  }
  if (options.stats || ::isatty(STDERR_FILENO) != 0) printStats(err, system, settings, stats);
  bool warnings = stats.terminatedByFmu || stats.forcedSteps > 0;
  for (std::size_t i = 0; i < system.size(); ++i) warnings = warnings || system.component(i).slave().warningCount() > 0;
  return warnings ? kExitWarnings : kExitOk;
}

}  // namespace fmumaster
