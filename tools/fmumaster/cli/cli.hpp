// The fmumaster command line as functions, so main() stays a thin dispatcher and tests
// can run a command in-process.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "check/check.hpp"

namespace fmumaster {

// Exit codes: the run was clean, the FMU reported warnings, or something failed.
constexpr int kExitOk = 0;
constexpr int kExitWarnings = 1;
constexpr int kExitError = 2;

struct SimulateOptions {
  std::string fmu;
  std::optional<double> startTime;
  std::optional<double> stopTime;
  std::optional<double> outputInterval;
  std::vector<std::pair<std::string, std::string>> startValues;
  std::string inputFile;
  std::string outputFile;  // empty: standard output
  std::vector<std::string> outputVariables;  // empty: all outputs
  bool loggingOn = false;
  bool logFmiCalls = false;
};

// The whole text as a number, or Error naming the option.
double parseNumberArgument(const std::string& option, const std::string& text);

// Parses the arguments after "simulate". Throws Error on unknown or incomplete options.
SimulateOptions parseSimulateArguments(const std::vector<std::string>& args);

struct CosimCommandOptions {
  std::string system;                 // .ssp or .ssd
  std::optional<std::string> algorithm;  // jacobi, gauss-seidel, adaptive
  std::optional<double> startTime;
  std::optional<double> stopTime;
  std::optional<double> step;
  double tolerance = 1e-4;
  std::optional<double> minStep;
  std::optional<double> maxStep;
  bool solveLoops = false;
  int maxLoopIterations = 100;
  unsigned threads = 1;
  std::vector<std::pair<std::string, std::string>> parameters;  // COMPONENT.NAME VALUE
  std::vector<std::string> outputVariables;                     // COMPONENT.NAME; empty: connections
  std::string outputFile;    // empty: standard output
  std::string stepLog;       // --step-log FILE
  std::string stepSequence;  // --step-sequence FILE
  bool stats = false;
  bool loggingOn = false;
};

// Parses the arguments after "cosim". Throws Error on unknown or incomplete options.
CosimCommandOptions parseCosimArguments(const std::vector<std::string>& args);
// Exit code: 0 clean, 1 warnings (FMU warnings, steps forced at the minimum step, an FMU
// ended the run), 2 error (a message "error:" for the system and options, "FMU failure:"
// naming the component for a failed FMI call).
int runCosim(const CosimCommandOptions& options, std::ostream& out, std::ostream& err);

struct CheckCommandOptions {
  check::CheckOptions check;
  std::string jsonReport;   // --report FILE.json; empty: none
  std::string junitReport;  // --junit FILE.xml; empty: none
  bool strict = false;      // warnings make exit code 1 and JUnit failures
};

// Parses the arguments after "check". Throws Error on unknown or incomplete options.
CheckCommandOptions parseCheckArguments(const std::vector<std::string>& args);
// Exit code: 2 on any error finding, 1 on warnings with --strict, else 0.
int runCheckCommand(const CheckCommandOptions& options, std::ostream& out, std::ostream& err);

void printUsage(std::ostream& out);
int runInfo(const std::string& fmuPath, std::ostream& out, std::ostream& err);
int runSimulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);
// Entry point of the CLI: args[0] is the subcommand.
int runCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace fmumaster
