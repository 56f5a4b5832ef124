#include "core/ssp_parameters.hpp"

#include "core/error.hpp"
#include "core/ssp_xml.hpp"
#include "core/xml_util.hpp"

namespace fmumaster::ssp {
namespace {

struct ValueElement {
  const char* name;
  VariableType type;
};
constexpr ValueElement kValueElements[] = {{"Real", VariableType::Real},
                                           {"Integer", VariableType::Integer},
                                           {"Boolean", VariableType::Boolean},
                                           {"String", VariableType::String},
                                           {"Enumeration", VariableType::Enumeration}};

SspParameter readParameter(const xmlNode* node, const std::string& file, const std::string& prefix) {
  SspParameter p;
  p.where = at(file, node);
  const auto name = xml::attribute(node, "name");
  if (!name || name->empty()) throw Error(p.where + ": ssv:Parameter without a name");
  p.name = prefix + *name;
  const xmlNode* valueNode = nullptr;
  for (const xmlNode* child : xml::children(node)) {
    if (is(child, kSsv, "Annotations")) continue;
    bool known = false;
    for (const ValueElement& e : kValueElements) {
      if (is(child, kSsv, e.name)) {
        known = true;
        p.type = e.type;
      }
    }
    if (is(child, kSsv, "Binary")) {
      throw Error(at(file, child) + ": parameter \"" + p.name + "\": ssv:Binary values are not supported");
    }
    if (!known) throw Error(at(file, child) + ": parameter \"" + p.name + "\": unexpected " + qualifiedName(child));
    if (valueNode != nullptr) throw Error(at(file, child) + ": parameter \"" + p.name + "\" has two values");
    valueNode = child;
  }
  if (valueNode == nullptr) throw Error(p.where + ": parameter \"" + p.name + "\" has no value element");
  const auto value = xml::attribute(valueNode, "value");
  if (!value) throw Error(at(file, valueNode) + ": parameter \"" + p.name + "\": " + qualifiedName(valueNode) + " without a value");
  p.value = *value;
  p.unit = xml::attributeOr(valueNode, "unit");
  return p;
}

std::vector<SspParameter> readSetFile(const std::filesystem::path& path, const std::string& shownName,
                                      const std::string& prefix) {
  const std::string text = readTextFile(path);
  const xml::DocPtr doc = xml::parse(text, shownName);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!is(root, kSsv, "ParameterSet")) {
    throw Error(shownName + ": the root element is " + qualifiedName(root) + ", not ssv:ParameterSet (namespace " +
                kSsv + ")");
  }
  return readParameterSet(root, shownName, prefix);
}

}  // namespace

std::vector<SspParameter> readParameterSet(const xmlNode* set, const std::string& file, const std::string& prefix) {
  std::vector<SspParameter> result;
  for (const xmlNode* child : xml::children(set)) {
    if (is(child, kSsv, "Parameters")) {
      for (const xmlNode* p : xml::children(child)) {
        if (!is(p, kSsv, "Parameter")) throw Error(at(file, p) + ": unexpected " + qualifiedName(p) + " in ssv:Parameters");
        result.push_back(readParameter(p, file, prefix));
      }
    } else if (!is(child, kSsv, "Enumerations") && !is(child, kSsv, "Units") && !is(child, kSsv, "Annotations")) {
      throw Error(at(file, child) + ": unexpected " + qualifiedName(child) + " in ssv:ParameterSet");
    }
  }
  return result;
}

std::vector<SspParameter> readParameterBindings(const xmlNode* bindings, const std::string& file,
                                                const std::filesystem::path& folder, const SourceRules& rules) {
  std::vector<SspParameter> result;
  for (const xmlNode* binding : xml::children(bindings)) {
    const std::string where = at(file, binding);
    if (!is(binding, kSsd, "ParameterBinding")) {
      throw Error(where + ": unexpected " + qualifiedName(binding) + " in ssd:ParameterBindings");
    }
    const std::string type = xml::attributeOr(binding, "type", "application/x-ssp-parameter-set");
    if (type != "application/x-ssp-parameter-set") {
      throw Error(where + ": ssd:ParameterBinding of type \"" + type +
                  "\" is not supported (only application/x-ssp-parameter-set)");
    }
    if (xml::attributeOr(binding, "sourceBase", "SSD") != "SSD") {
      throw Error(where + ": ssd:ParameterBinding with sourceBase=\"component\" is not supported");
    }
    const std::string prefix = xml::attributeOr(binding, "prefix");
    const xmlNode* inlineValues = nullptr;
    for (const xmlNode* child : xml::children(binding)) {
      if (is(child, kSsd, "ParameterValues")) {
        inlineValues = child;
      } else if (is(child, kSsd, "ParameterMapping")) {
        throw Error(at(file, child) + ": ssd:ParameterMapping is not supported (parameter names must be the variables' names)");
      } else if (!is(child, kSsd, "Annotations")) {
        throw Error(at(file, child) + ": unexpected " + qualifiedName(child) + " in ssd:ParameterBinding");
      }
    }
    const auto source = xml::attribute(binding, "source");
    if (source && inlineValues != nullptr) {
      throw Error(where + ": ssd:ParameterBinding has both a source and inline ssd:ParameterValues");
    }
    std::vector<SspParameter> values;
    if (source) {
      const std::filesystem::path path = resolveSource(folder, *source, rules, where);
      values = readSetFile(path, shownName(path, folder, rules), prefix);
    } else if (inlineValues != nullptr) {
      const std::vector<const xmlNode*> sets = xml::children(inlineValues);
      if (sets.size() != 1 || !is(sets[0], kSsv, "ParameterSet")) {
        throw Error(at(file, inlineValues) + ": ssd:ParameterValues must hold one ssv:ParameterSet (namespace " +
                    std::string(kSsv) + ")");
      }
      values = readParameterSet(sets[0], file, prefix);
    } else {
      throw Error(where + ": ssd:ParameterBinding has neither a source nor ssd:ParameterValues");
    }
    result.insert(result.end(), values.begin(), values.end());
  }
  return result;
}

}  // namespace fmumaster::ssp
