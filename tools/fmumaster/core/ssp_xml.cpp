#include "core/ssp_xml.hpp"

#include <fstream>
#include <iterator>
#include <system_error>

#include "core/error.hpp"
#include "core/xml_util.hpp"

namespace fmumaster::ssp {

bool is(const xmlNode* node, const char* ns, const char* localName) noexcept {
  return xml::isElement(node, localName) && node->ns != nullptr && node->ns->href != nullptr &&
         xmlStrcmp(node->ns->href, reinterpret_cast<const xmlChar*>(ns)) == 0;
}

std::string qualifiedName(const xmlNode* node) {
  const std::string local = xml::name(node);
  if (node->ns == nullptr || node->ns->href == nullptr) return local;
  const std::string href = reinterpret_cast<const char*>(node->ns->href);
  if (href == kSsd) return "ssd:" + local;
  if (href == kSsc) return "ssc:" + local;
  if (href == kSsv) return "ssv:" + local;
  return "{" + href + "}" + local;
}

std::string at(const std::string& file, const xmlNode* node) { return file + ":" + std::to_string(xml::line(node)); }

std::string readTextFile(const std::filesystem::path& file, const std::uintmax_t maxBytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(file.string() + ": no such file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw Error(file.string() + ": cannot read: " + ec.message());
  if (size > maxBytes) throw Error(file.string() + ": " + std::to_string(size) + " bytes, more than a system file may have");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace fmumaster::ssp
