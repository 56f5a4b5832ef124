// RAII wrappers around libxml2 for the tests: documents, XSD validation, XPath queries.
#pragma once

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>
#include <libxml/xpath.h>

#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace gp::test {

struct XmlDeleter {
  void operator()(xmlDoc* p) const { xmlFreeDoc(p); }
  void operator()(xmlSchemaParserCtxt* p) const { xmlSchemaFreeParserCtxt(p); }
  void operator()(xmlSchema* p) const { xmlSchemaFree(p); }
  void operator()(xmlSchemaValidCtxt* p) const { xmlSchemaFreeValidCtxt(p); }
  void operator()(xmlXPathContext* p) const { xmlXPathFreeContext(p); }
  void operator()(xmlXPathObject* p) const { xmlXPathFreeObject(p); }
  void operator()(xmlChar* p) const { xmlFree(p); }
};
template <class T>
using XmlPtr = std::unique_ptr<T, XmlDeleter>;

inline XmlPtr<xmlDoc> parseXml(const std::string& text) {
  return XmlPtr<xmlDoc>(xmlReadMemory(text.data(), static_cast<int>(text.size()), "memory.xml",
                                      nullptr, XML_PARSE_NONET));
}

inline void collectError(void* sink, const xmlError* error) {
  if (error != nullptr && error->message != nullptr)
    static_cast<std::string*>(sink)->append(error->message);
}

// The FMI 2.0 schema, or null (with the reason in errors) when it cannot be read.
class Fmi2Schema {
 public:
  explicit Fmi2Schema(const std::filesystem::path& xsd) {
    const XmlPtr<xmlSchemaParserCtxt> parser(xmlSchemaNewParserCtxt(xsd.c_str()));
    if (!parser) return;
    xmlSchemaSetParserStructuredErrors(parser.get(), reinterpretError, &errors_);
    schema_.reset(xmlSchemaParse(parser.get()));
  }
  bool loaded() const { return schema_ != nullptr; }
  // Empty when valid, else the validator's messages.
  std::string validate(xmlDoc* doc) {
    const XmlPtr<xmlSchemaValidCtxt> context(xmlSchemaNewValidCtxt(schema_.get()));
    std::string messages;
    xmlSchemaSetValidStructuredErrors(context.get(), reinterpretError, &messages);
    const int result = xmlSchemaValidateDoc(context.get(), doc);
    if (result != 0 && messages.empty()) messages = "invalid (code " + std::to_string(result) + ")";
    return messages;
  }
  const std::string& errors() const { return errors_; }

 private:
  // libxml2 2.9 declares the handler with a non-const error pointer.
  static void reinterpretError(void* sink, xmlError* error) { collectError(sink, error); }
  XmlPtr<xmlSchema> schema_;
  std::string errors_;
};

// Values of an attribute over all nodes an XPath expression selects.
inline std::vector<std::string> xpathAttribute(xmlDoc* doc, const std::string& path,
                                               const char* attribute) {
  const XmlPtr<xmlXPathContext> context(xmlXPathNewContext(doc));
  const XmlPtr<xmlXPathObject> result(
      xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(path.c_str()), context.get()));
  std::vector<std::string> values;
  if (!result || result->nodesetval == nullptr) return values;
  for (int i = 0; i < result->nodesetval->nodeNr; ++i) {
    const XmlPtr<xmlChar> value(
        xmlGetProp(result->nodesetval->nodeTab[i], reinterpret_cast<const xmlChar*>(attribute)));
    values.emplace_back(value ? reinterpret_cast<const char*>(value.get()) : "<absent>");
  }
  return values;
}

}  // namespace gp::test
