// An FMU file opened for use: extracted into a private temporary folder, its
// modelDescription.xml parsed, its Linux binary located. The folder lives as long as the Fmu.
#pragma once

#include <filesystem>
#include <string>

#include "archive.hpp"
#include "model_description.hpp"
#include "temp_dir.hpp"

namespace fmumaster {

class Fmu {
 public:
  // Throws Error when the archive is unsafe or corrupt, the description is missing, not
  // FMI 2.0 co-simulation, or binaries/linux64/<modelIdentifier>.so is missing.
  explicit Fmu(const std::filesystem::path& file, const ExtractLimits& limits = {});

  const std::filesystem::path& file() const noexcept { return file_; }
  const std::filesystem::path& directory() const noexcept { return dir_.path(); }
  const ModelDescription& description() const noexcept { return description_; }
  std::filesystem::path binary() const;
  std::filesystem::path resourcesDirectory() const { return dir_.path() / "resources"; }
  // file:///... URI of the resources folder, percent-encoded, with a trailing slash so an
  // FMU that appends a file name to it still gets a valid URI.
  std::string resourceUri() const;

 private:
  std::filesystem::path file_;
  TempDir dir_;
  ModelDescription description_;
};

// RFC 3986 file URI of an absolute path: every byte but unreserved characters and '/'
// is percent-encoded.
std::string fileUri(const std::filesystem::path& absolutePath);

}  // namespace fmumaster
