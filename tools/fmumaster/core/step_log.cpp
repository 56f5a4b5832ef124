#include "core/step_log.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

#include "core/error.hpp"
#include "core/input_table.hpp"
#include "core/recorder.hpp"

namespace fmumaster {

void writeStepLog(std::ostream& out, const std::vector<AcceptedStep>& steps) {
  out << "time,step,rejected\n";
  for (const AcceptedStep& s : steps) out << formatDouble(s.time) << ',' << formatDouble(s.step) << ',' << s.rejected << '\n';
  out.flush();
  if (!out) throw Error("writing the step log failed");
}

std::vector<AcceptedStep> parseStepLog(std::istream& in, const std::string& source) {
  std::string line;
  if (!std::getline(in, line) || line != "time,step,rejected") {
    throw Error(source + ":1: expected the header \"time,step,rejected\" of a step log (--step-log)");
  }
  std::vector<AcceptedStep> steps;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(number);
    const std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() != 3) throw Error(where + ": expected 3 cells, found " + std::to_string(cells.size()));
    AcceptedStep s;
    const auto parse = [&](const std::string& text, auto& value, const char* what) {
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
        throw Error(where + ": " + what + " \"" + text + "\" is not a number");
      }
    };
    parse(cells[0], s.time, "time");
    parse(cells[1], s.step, "step");
    parse(cells[2], s.rejected, "rejected");
    if (!std::isfinite(s.time) || !std::isfinite(s.step) || !(s.step > 0.0) || s.rejected < 0) {
      throw Error(where + ": time must be finite, step positive, rejected not negative");
    }
    if (!steps.empty() && !(s.time > steps.back().time)) throw Error(where + ": times must increase");
    steps.push_back(s);
  }
  if (steps.empty()) throw Error(source + ": no steps");
  return steps;
}

std::vector<AcceptedStep> readStepLog(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error("cannot read the step sequence " + file.string());
  return parseStepLog(in, file.string());
}

}  // namespace fmumaster
