// Parameter bindings of SSP 1.0 (ssd:ParameterBindings) and the parameter sets they bind
// (ssv:ParameterSet, inline in ssd:ParameterValues or in an .ssv file).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <libxml/tree.h>

#include "core/ssp.hpp"
#include "core/ssp_source.hpp"

namespace fmumaster::ssp {

// Every ssd:ParameterBinding of `bindings` in document order, each binding's parameters
// with its prefix prepended. Refuses a ParameterMapping, a binding type other than
// application/x-ssp-parameter-set, sourceBase="component", a binding with both a source
// and inline values, and ssv:Binary values.
std::vector<SspParameter> readParameterBindings(const xmlNode* bindings, const std::string& file,
                                                const std::filesystem::path& folder, const SourceRules& rules);

// The ssv:Parameter elements of an ssv:ParameterSet, names prefixed with `prefix`.
std::vector<SspParameter> readParameterSet(const xmlNode* set, const std::string& file, const std::string& prefix);

}  // namespace fmumaster::ssp
