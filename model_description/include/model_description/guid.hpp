// A deterministic GUID: FNV-1a (128 bit) of a text, formatted {8-4-4-4-12} in hex.
// Not cryptographic; it only has to change whenever the description changes.
#pragma once

#include <string>
#include <string_view>

namespace gp::md {

std::string fnv1a128Guid(std::string_view text);

}  // namespace gp::md
