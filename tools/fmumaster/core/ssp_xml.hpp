// Namespaces and element tests shared by the SSP 1.0 readers (SystemStructure.ssd and .ssv
// files). SSP elements are recognised by namespace and local name, so an element of the
// right name in another namespace is not mistaken for one of ours.
#pragma once

#include <filesystem>
#include <string>

#include <libxml/tree.h>

namespace fmumaster::ssp {

// SSP 1.0 (Modelica Association, 2019), the namespaces of its schema files.
inline constexpr const char* kSsd = "http://ssp-standard.org/SSP1/SystemStructureDescription";
inline constexpr const char* kSsc = "http://ssp-standard.org/SSP1/SystemStructureCommon";
inline constexpr const char* kSsv = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

// An element with that namespace URI and local name.
bool is(const xmlNode* node, const char* ns, const char* localName) noexcept;
// "ssd:Component", "ssc:Real", "{urn:x}Foo": how messages name an element.
std::string qualifiedName(const xmlNode* node);
// "file:line" of the node, for messages.
std::string at(const std::string& file, const xmlNode* node);
// The whole file as text; throws Error when it cannot be read or exceeds maxBytes.
std::string readTextFile(const std::filesystem::path& file, std::uintmax_t maxBytes = std::uintmax_t{64} << 20);

}  // namespace fmumaster::ssp
