// The FMU binary: exactly the 34 fmi2 functions exported, only the C library needed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>
#include <set>
#include <sstream>
#include <string>

namespace {

struct PipeCloser {
  void operator()(FILE* f) const { pclose(f); }
};

bool haveTool(const std::string& tool) {
  return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

std::string run(const std::string& command) {
  const std::unique_ptr<FILE, PipeCloser> pipe(popen(command.c_str(), "r"));
  if (!pipe) return {};
  std::string out;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
  return out;
}

// fmi2Functions.h: the common and co-simulation functions.
const std::set<std::string> kFmi2Functions = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal",
    "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger",
    "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep",
    "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus"};

// Every FMU binary staged by the build (the fixture and the project's pump FMUs).
std::vector<std::string> stagedBinaries() {
  namespace fs = std::filesystem;
  std::vector<std::string> binaries;
  for (const fs::directory_entry& fmu : fs::directory_iterator(GP_FMU_OUTPUT_DIR)) {
    const fs::path dir = fmu.path() / "binaries" / "linux64";
    if (!fmu.is_directory() || !fs::exists(dir)) continue;
    for (const fs::directory_entry& so : fs::directory_iterator(dir))
      if (so.path().extension() == ".so") binaries.push_back(so.path().string());
  }
  return binaries;
}

TEST(FmuBinary, ExportsExactlyTheFmi2Functions) {
  ASSERT_EQ(kFmi2Functions.size(), 34u);
  if (!haveTool("nm")) GTEST_SKIP() << "nm not installed";
  const auto binaries = stagedBinaries();
  ASSERT_FALSE(binaries.empty());
  for (const std::string& so : binaries) {
    std::istringstream lines(run("nm -D --defined-only '" + so + "'"));
    std::set<std::string> exported;
    std::string line;
    while (std::getline(lines, line)) {
      std::istringstream fields(line);
      std::string address, type, name;
      if (fields >> address >> type >> name) exported.insert(name.substr(0, name.find('@')));
    }
    EXPECT_EQ(exported, kFmi2Functions) << so;
  }
}

TEST(FmuBinary, NeedsOnlyTheCLibrary) {
  if (!haveTool("readelf")) GTEST_SKIP() << "readelf not installed";
  // All parts of glibc. libpthread.so.0 is named on purpose: it holds the pthread functions
  // before glibc 2.34 (fmu_src/runtime/glibc_compat.c); later it is an empty stub.
  const std::set<std::string> allowed = {"libc.so.6", "libm.so.6", "libpthread.so.0", "ld-linux-x86-64.so.2"};
  const auto binaries = stagedBinaries();
  ASSERT_FALSE(binaries.empty());
  for (const std::string& so : binaries) {
    std::istringstream lines(run("readelf -d '" + so + "'"));
    std::string line;
    int needed = 0;
    while (std::getline(lines, line)) {
      if (line.find("(NEEDED)") == std::string::npos) continue;
      const auto open = line.find('[');
      const auto close = line.find(']');
      ASSERT_NE(open, std::string::npos);
      const std::string library = line.substr(open + 1, close - open - 1);
      EXPECT_TRUE(allowed.count(library)) << so << ": unexpected dependency " << library;
      ++needed;
    }
    EXPECT_GT(needed, 0) << so;
  }
}

TEST(FmuArchive, HoldsTheStandardLayoutWithRelativeEntries) {
  std::istringstream lines(run("'" GP_CMAKE_COMMAND "' -E tar tf '" GP_FIXTURE_FMU "'"));
  std::set<std::string> entries;
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    EXPECT_NE(line.front(), '/') << line;
    EXPECT_EQ(line.find('\\'), std::string::npos) << line;
    if (line.back() != '/') entries.insert(line);
  }
  const std::set<std::string> expected = {
      "modelDescription.xml", "binaries/linux64/FirstOrderTest.so",
      "documentation/index.html", "resources/fixture_info.txt"};
  EXPECT_EQ(entries, expected);
}

}  // namespace
