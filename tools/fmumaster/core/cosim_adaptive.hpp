// The adaptive master and its replay (see cosim.hpp), on an initialized Coupling.
#pragma once

#include <vector>

#include "core/cosim.hpp"
#include "core/coupling.hpp"

namespace fmumaster {

void runAdaptive(Coupling& coupling, const CosimSettings& settings, const std::vector<CosimObserver*>& observers,
                 CosimStats& stats, std::vector<AcceptedStep>* stepLog);

}  // namespace fmumaster
