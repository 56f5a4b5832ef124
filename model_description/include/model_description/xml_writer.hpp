// modelDescription.xml (FMI 2.0, co-simulation) generated from the variable table.
#pragma once

#include <string>
#include <string_view>

#include "model_description/model_info.hpp"

namespace gp::md {

// Validates the table (throws InvalidModelInfo naming the variable) and writes the whole
// description, with guid = computeGuid(info).
std::string generateModelDescription(const ModelInfo& info);
// Deterministic: a hash of the description text written with an empty guid, so any change
// of the interface (names, units, starts, capabilities, ...) changes the GUID.
std::string computeGuid(const ModelInfo& info);

// XML-escapes text for an attribute value or element content.
std::string xmlEscape(std::string_view text);
// Shortest text that reads back as exactly the same double.
std::string formatReal(double value);

}  // namespace gp::md
