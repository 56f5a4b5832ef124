#include "core/ssp_source.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "core/archive.hpp"
#include "core/error.hpp"

namespace fmumaster::ssp {
namespace {

int hexDigit(const char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percentDecode(const std::string& text, const std::string& what) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    const int hi = i + 2 < text.size() ? hexDigit(text[i + 1]) : -1;
    const int lo = i + 2 < text.size() ? hexDigit(text[i + 2]) : -1;
    if (hi < 0 || lo < 0) throw Error(what + ": bad percent-encoding");
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

// RFC 3986 sec. 3.1: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) followed by ':',
// before any '/', '?' or '#'. Empty when the reference is relative.
std::string schemeOf(const std::string& reference) {
  const std::size_t colon = reference.find(':');
  if (colon == std::string::npos || colon == 0) return {};
  if (reference.find_first_of("/?#") < colon) return {};
  if (!std::isalpha(static_cast<unsigned char>(reference[0]))) return {};
  for (std::size_t i = 1; i < colon; ++i) {
    const unsigned char c = static_cast<unsigned char>(reference[i]);
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return {};
  }
  return reference.substr(0, colon);
}

bool isInside(const std::filesystem::path& file, const std::filesystem::path& folder) {
  std::error_code ec;
  const std::filesystem::path f = std::filesystem::canonical(file, ec);
  if (ec) return false;
  const std::filesystem::path d = std::filesystem::canonical(folder, ec);
  if (ec) return false;
  const auto [end, _] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
  return end == d.end();
}

// file:///abs, file://localhost/abs, file:/abs (RFC 8089); the decoded absolute path.
std::filesystem::path fileUriPath(const std::string& source, const std::string& what) {
  std::string rest = source.substr(5);  // after "file:"
  if (rest.starts_with("//")) {
    const std::size_t slash = rest.find('/', 2);
    const std::string authority = rest.substr(2, slash == std::string::npos ? std::string::npos : slash - 2);
    if (!authority.empty() && authority != "localhost") {
      throw Error(what + ": file URI with host \"" + authority + "\" (only local files)");
    }
    rest = slash == std::string::npos ? std::string() : rest.substr(slash);
  }
  if (!rest.starts_with('/')) throw Error(what + ": a file: URI must hold an absolute path");
  const std::string path = percentDecode(rest, what);
  if (const std::string why = unsafeEntryReason(path.substr(1)); !why.empty()) throw Error(what + ": " + why);
  return path;
}

}  // namespace

std::string shownName(const std::filesystem::path& file, const std::filesystem::path& base, const SourceRules& rules) {
  if (rules.archive.empty()) return file.string();
  return rules.archive + ":" + file.lexically_relative(base).string();
}

std::filesystem::path resolveSource(const std::filesystem::path& base, const std::string& source,
                                    const SourceRules& rules, const std::string& where) {
  const std::string what = where + ": source \"" + source + "\"";
  if (source.empty()) throw Error(what + ": empty");
  if (source.find_first_of("?#") != std::string::npos) {
    throw Error(what + ": a query or fragment (an SSD inside an SSP, \"#...\") is not supported");
  }
  std::filesystem::path file;
  const std::string scheme = schemeOf(source);
  if (!scheme.empty()) {
    std::string lower;
    for (const char c : scheme) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower != "file" || !rules.allowFileUri) {
      throw Error(what + ": URI scheme \"" + scheme + ":\" is not supported (" +
                  (rules.allowFileUri ? "relative paths and file: URIs" : "relative paths only, inside the archive") +
                  ")");
    }
    file = fileUriPath(source, what);
  } else {
    const std::string path = percentDecode(source, what);
    if (const std::string why = unsafeEntryReason(path); !why.empty()) {
      throw Error(what + ": " + why + "; sources must stay inside the folder of the system file");
    }
    file = base / path;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(what + ": no such file " + file.string());
  if (!isInside(file, base)) throw Error(what + ": " + file.string() + " lies outside the folder of the system file");
  return file;
}

}  // namespace fmumaster::ssp
