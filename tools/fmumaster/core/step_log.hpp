// The accepted steps of an adaptive run as CSV (--step-log), read back for a replay
// (--step-sequence): a header "time,step,rejected", then per step its start time, its size
// (shortest round-trip doubles, so the replay computes the same times bitwise) and how many
// attempts were rejected before it.
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/cosim.hpp"

namespace fmumaster {

void writeStepLog(std::ostream& out, const std::vector<AcceptedStep>& steps);
// Throws Error naming `source` and the line for a bad header, cell or order.
std::vector<AcceptedStep> parseStepLog(std::istream& in, const std::string& source);
std::vector<AcceptedStep> readStepLog(const std::filesystem::path& file);

}  // namespace fmumaster
