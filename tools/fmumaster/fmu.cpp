#include "fmu.hpp"

#include <algorithm>
#include <cctype>

#include "error.hpp"

namespace fmumaster {

std::string fileUri(const std::filesystem::path& absolutePath) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string uri = "file://";
  for (const char c : absolutePath.string()) {
    const auto byte = static_cast<unsigned char>(c);
    const bool unreserved = (byte >= 'a' && byte <= 'z') || (byte >= 'A' && byte <= 'Z') ||
                            (byte >= '0' && byte <= '9') || c == '-' || c == '.' || c == '_' || c == '~';
    if (unreserved || c == '/') {
      uri += c;
    } else {
      uri += '%';
      uri += hex[byte >> 4];
      uri += hex[byte & 0x0F];
    }
  }
  return uri;
}

Fmu::Fmu(const std::filesystem::path& file, const ExtractLimits& limits)
    : file_(file), dir_(extractToTempDir(file, limits)) {
  const std::filesystem::path xml = dir_.path() / "modelDescription.xml";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(xml, ec)) throw Error(file.string() + ": modelDescription.xml missing");
  description_ = readModelDescription(xml);
  // The identifier becomes a file name; the spec requires a C identifier, which also
  // keeps "../" out of the path we dlopen.
  const std::string& id = description_.coSimulation.modelIdentifier;
  const bool valid = !id.empty() && (std::isalpha(static_cast<unsigned char>(id[0])) != 0 || id[0] == '_') &&
                     std::all_of(id.begin(), id.end(), [](const char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
                     });
  if (!valid) throw Error(file.string() + ": modelIdentifier \"" + id + "\" is not a valid C identifier");
  if (!std::filesystem::is_regular_file(binary(), ec)) {
    throw Error(file.string() + ": binaries/linux64/" + description_.coSimulation.modelIdentifier +
                ".so missing (the FMU has no binary for this platform)");
  }
}

std::filesystem::path Fmu::binary() const {
  return dir_.path() / "binaries" / "linux64" / (description_.coSimulation.modelIdentifier + ".so");
}

std::string Fmu::resourceUri() const {
  return fileUri(std::filesystem::absolute(resourcesDirectory())) + "/";
}

}  // namespace fmumaster
