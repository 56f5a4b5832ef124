#include <charconv>
#include <exception>
#include <ostream>
#include <system_error>

#include "cli/cli.hpp"
#include "core/error.hpp"

namespace fmumaster {

double parseNumberArgument(const std::string& option, const std::string& text) {
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    throw Error(option + ": \"" + text + "\" is not a number");
  }
  return value;
}

SimulateOptions parseSimulateArguments(const std::vector<std::string>& args) {
  SimulateOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](const int count = 1) -> const std::string& {
      if (i + static_cast<std::size_t>(count) >= args.size()) {
        throw Error(a + " needs " + (count == 1 ? "a value" : std::to_string(count) + " values"));
      }
      return args[++i];
    };
    if (a == "--start-time") {
      o.startTime = parseNumberArgument(a, value());
    } else if (a == "--stop-time") {
      o.stopTime = parseNumberArgument(a, value());
    } else if (a == "--output-interval") {
      o.outputInterval = parseNumberArgument(a, value());
    } else if (a == "--start-value") {
      const std::string& name = value(2);
      o.startValues.emplace_back(name, args[++i]);
    } else if (a == "--input-file") {
      o.inputFile = value();
    } else if (a == "--output-file") {
      o.outputFile = value();
    } else if (a == "--output-variable") {
      o.outputVariables.push_back(value());
    } else if (a == "--logging-on") {
      o.loggingOn = true;
    } else if (a == "--log-fmi-calls") {
      o.logFmiCalls = true;
    } else if (a.starts_with("-")) {
      throw Error("unknown option " + a + " (see fmumaster --help)");
    } else if (o.fmu.empty()) {
      o.fmu = a;
    } else {
      throw Error("more than one FMU given: " + o.fmu + " and " + a);
    }
  }
  if (o.fmu.empty()) throw Error("simulate needs an FMU file (see fmumaster --help)");
  return o;
}

void printUsage(std::ostream& out) {
  out << "fmumaster: simulate FMI 2.0 co-simulation FMUs\n"
         "\n"
         "usage:\n"
         "  fmumaster info FMU                 model, capabilities, default experiment, variables\n"
         "  fmumaster simulate [options] FMU   fixed communication step simulation\n"
         "  fmumaster check [options] FMU      FMI 2.0 compliance check (rules: tools/fmumaster/README.md)\n"
         "  fmumaster cosim [options] SYSTEM   co-simulation of the FMUs of an SSP 1.0 system (.ssp or .ssd)\n"
         "  fmumaster --help\n"
         "\n"
         "simulate options (defaults from the FMU's DefaultExperiment):\n"
         "  --start-time T             start time (default startTime, else 0)\n"
         "  --stop-time T              stop time (default stopTime, else start + 1)\n"
         "  --output-interval H        communication step (default stepSize, else (stop-start)/500)\n"
         "  --start-value NAME VALUE   set a start value before initialization (repeatable)\n"
         "  --input-file CSV           inputs: first column time, others named like FMU inputs\n"
         "  --output-file CSV          results (default: standard output)\n"
         "  --output-variable NAME     variable to record (repeatable; default: all outputs)\n"
         "  --logging-on               instantiate with loggingOn and print the FMU's log\n"
         "  --log-fmi-calls            print every FMI call with its arguments and status\n"
         "\n"
         "cosim options (defaults from the system's DefaultExperiment):\n"
         "  --algorithm A              jacobi, gauss-seidel (default) or adaptive\n"
         "  --start-time T, --stop-time T   (default startTime, else 0; stopTime, else start + 1)\n"
         "  --step H                   communication step, adaptive: the first (default: the system's\n"
         "                             annotation, else (stop-start)/500)\n"
         "  --tolerance RTOL           coupling error (adaptive) and algebraic loops (default 1e-4)\n"
         "  --min-step H, --max-step H adaptive bounds (default 1e-6 and 1/10 of the time span)\n"
         "  --solve-loops              solve algebraic loops per step by fixed-point iteration\n"
         "  --max-loop-iterations N    per loop and step (default 100)\n"
         "  --threads N                threads for the jacobi and adaptive steps (default 1)\n"
         "  --parameter C.NAME VALUE   start value of variable NAME of component C (repeatable)\n"
         "  --output-variable C.NAME   variable to record (repeatable; default: every connection)\n"
         "  --output-file CSV          results (default: standard output)\n"
         "  --step-log FILE            adaptive: write the accepted steps\n"
         "  --step-sequence FILE       replay the accepted steps of a step log, no error control\n"
         "  --stats                    statistics on stderr (also when stderr is a terminal)\n"
         "  --logging-on               instantiate with loggingOn\n"
         "\n"
         "check options:\n"
         "  --schema DIR               also validate against DIR/fmi2ModelDescription.xsd\n"
         "  --report FILE.json         write the findings and every rule's outcome as JSON\n"
         "  --junit FILE.xml           write a JUnit report: one testcase per rule\n"
         "  --strict                   warnings count as failures (exit code 1, JUnit failures)\n"
         "  --max-glibc X.Y            newest glibc symbol version allowed (default 2.28)\n"
         "  --timeout S                seconds per group of dynamic checks (default 120)\n"
         "  --skip-dynamic             no dynamic checks (the binary is not loaded)\n"
         "\n"
         "exit code: 0 success, 1 the FMU reported warnings, 2 error\n"
         "check: 2 on any error finding, 1 on warnings with --strict, else 0\n";
}

int runCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      printUsage(args.empty() ? err : out);
      return args.empty() ? kExitError : kExitOk;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    const std::string& command = args[0];
    if (command == "info") {
      const bool help = rest.size() == 1 && (rest[0] == "--help" || rest[0] == "-h");
      if (rest.size() == 1 && !help) return runInfo(rest[0], out, err);
      (help ? out : err) << "usage: fmumaster info FMU\n";
      return help ? kExitOk : kExitError;
    }
    if (command == "simulate") {
      for (const auto& a : rest) {
        if (a == "--help" || a == "-h") {
          printUsage(out);
          return kExitOk;
        }
      }
      return runSimulate(parseSimulateArguments(rest), out, err);
    }
    if (command == "cosim") {
      for (const auto& a : rest) {
        if (a == "--help" || a == "-h") {
          printUsage(out);
          return kExitOk;
        }
      }
      return runCosim(parseCosimArguments(rest), out, err);
    }
    if (command == "check") {
      for (const auto& a : rest) {
        if (a == "--help" || a == "-h") {
          printUsage(out);
          return kExitOk;
        }
      }
      return runCheckCommand(parseCheckArguments(rest), out, err);
    }
    err << "fmumaster: unknown command \"" << command << "\" (see fmumaster --help)\n";
    return kExitError;
  } catch (const std::exception& e) {
    err << "fmumaster: error: " << e.what() << '\n';
    return kExitError;
  }
}

}  // namespace fmumaster
