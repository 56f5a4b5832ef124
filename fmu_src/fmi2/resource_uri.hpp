// fmuResourceLocation (a URI, FMI 2.0 section 2.1.5) -> local directory path.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gp::fmi2 {

// Accepts file:/path, file:///path, file://localhost/path (scheme case-insensitive), with
// percent-encoding (%20 ...) decoded, and, leniently, a plain absolute path. An empty
// location gives "" (no resources). A trailing '/' is removed (except for the root).
// nullopt: not a local file location (other scheme, remote host, relative path, or a
// percent-encoding that decodes to a NUL byte).
std::optional<std::string> resourceDirectoryFromUri(std::string_view uri);

}  // namespace gp::fmi2
