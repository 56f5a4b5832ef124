// Where a source attribute of an SSD (a component's FMU, a parameter set's .ssv) points:
// a relative URI reference resolved against the folder of the SSD (SSP 1.0 sec. 5.3.1, the
// root of an .ssp archive), that must stay inside that folder.
#pragma once

#include <filesystem>
#include <string>

namespace fmumaster::ssp {

struct SourceRules {
  // A bare .ssd may also name its files by file: URIs (file:///abs/path, file:/abs/path),
  // as long as they lie inside its folder; in an .ssp only relative references make sense.
  bool allowFileUri = false;
  // The .ssp file for an archive (messages then name "x.ssp:resources/y.ssv"); empty for a
  // folder (messages give the full path).
  std::string archive;
};

// How messages name a file of the folder.
std::string shownName(const std::filesystem::path& file, const std::filesystem::path& base, const SourceRules& rules);

// Resolves `source` (as written in the attribute) against `base`. Refuses, naming `where`
// and the reason: an empty reference, a URI scheme other than file: (http:, a drive letter),
// a query or fragment (an SSD inside an SSP is not supported), an absolute path, a ".."
// component, a backslash, a control character, bad percent-encoding, a file that does not
// exist, and one that only a symbolic link brings inside the folder.
std::filesystem::path resolveSource(const std::filesystem::path& base, const std::string& source,
                                    const SourceRules& rules, const std::string& where);

}  // namespace fmumaster::ssp
