// SystemStructure.ssd (SSP 1.0 sec. 5) into SspSystem. Each element's children are
// dispatched explicitly: what we support is read, pure graphics and annotations are
// skipped, and anything else is refused naming it, because an element we silently ignored
// (a nested system, a signal dictionary, a parameter mapping) would simulate another
// system than the one the file describes.
#include <cstring>
#include <fstream>
#include <set>

#include "core/error.hpp"
#include "core/ssp.hpp"
#include "core/ssp_parameters.hpp"
#include "core/ssp_source.hpp"
#include "core/ssp_xml.hpp"
#include "core/xml_util.hpp"

namespace fmumaster {

const SspConnector* SspComponent::findConnector(const std::string& connectorName) const noexcept {
  for (const SspConnector& c : connectors) {
    if (c.name == connectorName) return &c;
  }
  return nullptr;
}

const SspComponent* SspSystem::findComponent(const std::string& componentName) const noexcept {
  for (const SspComponent& c : components) {
    if (c.name == componentName) return &c;
  }
  return nullptr;
}

namespace {

using ssp::at;
using ssp::is;
using ssp::kSsc;
using ssp::kSsd;
using ssp::qualifiedName;

struct Context {
  std::string file;
  std::filesystem::path folder;
  ssp::SourceRules rules;

  [[noreturn]] void refuse(const xmlNode* node, const std::string& why) const { throw Error(at(file, node) + ": " + why); }
  [[noreturn]] void unexpected(const xmlNode* node, const char* parent) const {
    refuse(node, "unexpected " + qualifiedName(node) + " in " + parent);
  }
  std::string required(const xmlNode* node, const char* attribute) const {
    const auto value = xml::attribute(node, attribute);
    if (!value || value->empty()) refuse(node, qualifiedName(node) + " without the attribute " + attribute);
    return *value;
  }
};

bool isGraphicsOrAnnotation(const xmlNode* node) {
  for (const char* name : {"Annotations", "ElementGeometry", "ConnectorGeometry", "ConnectionGeometry",
                           "SystemGeometry", "GraphicalElements"}) {
    if (is(node, kSsd, name)) return true;
  }
  return false;
}

Causality connectorKind(const Context& ctx, const xmlNode* node, const std::string& kind) {
  if (kind == "input") return Causality::input;
  if (kind == "output") return Causality::output;
  if (kind == "parameter") return Causality::parameter;
  if (kind == "calculatedParameter") return Causality::calculatedParameter;
  if (kind == "inout") ctx.refuse(node, "connector kind \"inout\" is not supported (FMI 2.0 has no such causality)");
  ctx.refuse(node, "connector kind \"" + kind + "\" is not one of input, output, parameter, calculatedParameter");
}

std::vector<SspConnector> readConnectors(const Context& ctx, const xmlNode* connectors, const std::string& owner) {
  std::vector<SspConnector> result;
  std::set<std::string> names;
  for (const xmlNode* node : xml::children(connectors)) {
    if (!is(node, kSsd, "Connector")) ctx.unexpected(node, "ssd:Connectors");
    SspConnector c;
    c.where = at(ctx.file, node);
    c.name = ctx.required(node, "name");
    c.kind = connectorKind(ctx, node, ctx.required(node, "kind"));
    if (!names.insert(c.name).second) ctx.refuse(node, owner + " has two connectors named \"" + c.name + "\"");
    for (const xmlNode* child : xml::children(node)) {
      constexpr std::pair<const char*, VariableType> types[] = {{"Real", VariableType::Real},
                                                                {"Integer", VariableType::Integer},
                                                                {"Boolean", VariableType::Boolean},
                                                                {"String", VariableType::String},
                                                                {"Enumeration", VariableType::Enumeration}};
      bool known = isGraphicsOrAnnotation(child);
      for (const auto& [name, type] : types) {
        if (is(child, kSsc, name)) {
          c.type = type;
          known = true;
        }
      }
      if (is(child, kSsc, "Binary")) ctx.refuse(child, "connector \"" + c.name + "\": ssc:Binary is not supported");
      if (!known) ctx.unexpected(child, "ssd:Connector");
    }
    result.push_back(std::move(c));
  }
  return result;
}

SspComponent readComponent(const Context& ctx, const xmlNode* node) {
  SspComponent c;
  c.where = at(ctx.file, node);
  c.name = ctx.required(node, "name");
  const std::string what = "component \"" + c.name + "\"";
  const std::string type = xml::attributeOr(node, "type", "application/x-fmu-sharedlibrary");
  if (type != "application/x-fmu-sharedlibrary") {
    ctx.refuse(node, what + " has type \"" + type + "\": only FMUs (application/x-fmu-sharedlibrary) are supported");
  }
  const std::string implementation = xml::attributeOr(node, "implementation", "any");
  if (implementation != "any" && implementation != "CoSimulation") {
    ctx.refuse(node, what + ": implementation \"" + implementation + "\" is not supported (co-simulation FMUs only)");
  }
  c.fmu = ssp::resolveSource(ctx.folder, ctx.required(node, "source"), ctx.rules, c.where + ": " + what);
  for (const xmlNode* child : xml::children(node)) {
    if (is(child, kSsd, "Connectors")) {
      c.connectors = readConnectors(ctx, child, what);
    } else if (is(child, kSsd, "ParameterBindings")) {
      c.parameters = ssp::readParameterBindings(child, ctx.file, ctx.folder, ctx.rules);
    } else if (!isGraphicsOrAnnotation(child)) {
      ctx.unexpected(child, "ssd:Component");
    }
  }
  return c;
}

SspConnection readConnection(const Context& ctx, const xmlNode* node) {
  SspConnection c;
  c.where = at(ctx.file, node);
  c.startConnector = ctx.required(node, "startConnector");
  c.endConnector = ctx.required(node, "endConnector");
  const auto start = xml::attribute(node, "startElement");
  const auto end = xml::attribute(node, "endElement");
  if (!start || !end) {
    ctx.refuse(node, "connection " + (start ? *start + "." : std::string()) + c.startConnector + " -> " +
                         (end ? *end + "." : std::string()) + c.endConnector +
                         " uses a connector of the system itself (no startElement/endElement): system-level "
                         "connectors are not supported, connect the components directly");
  }
  c.startElement = *start;
  c.endElement = *end;
  c.suppressUnitConversion = xml::boolOr(node, "suppressUnitConversion", false, c.where);
  for (const xmlNode* child : xml::children(node)) {
    if (is(child, kSsc, "LinearTransformation")) {
      const std::string where = at(ctx.file, child) + ": ssc:LinearTransformation";
      c.transformation = SspLinearTransformation{xml::optionalDouble(child, "factor", where).value_or(1.0),
                                                 xml::optionalDouble(child, "offset", where).value_or(0.0)};
    } else if (is(child, kSsc, "BooleanMappingTransformation") || is(child, kSsc, "IntegerMappingTransformation") ||
               is(child, kSsc, "EnumerationMappingTransformation")) {
      ctx.refuse(child, qualifiedName(child) + " is not supported (only ssc:LinearTransformation)");
    } else if (!isGraphicsOrAnnotation(child)) {
      ctx.unexpected(child, "ssd:Connection");
    }
  }
  return c;
}

// Only the connectors a system declares can be connected; kinds must point the right way.
void checkConnection(const SspSystem& system, const SspConnection& c) {
  const auto connector = [&](const std::string& element, const std::string& name) {
    const SspComponent* component = system.findComponent(element);
    if (component == nullptr) throw Error(c.where + ": connection names the element \"" + element + "\", which the system does not have");
    const SspConnector* found = component->findConnector(name);
    if (found == nullptr) {
      throw Error(c.where + ": connection names the connector \"" + element + "." + name +
                  "\", which component \"" + element + "\" does not declare in its ssd:Connectors");
    }
    return found;
  };
  const SspConnector* start = connector(c.startElement, c.startConnector);
  const SspConnector* end = connector(c.endElement, c.endConnector);
  const std::string name = c.startElement + "." + c.startConnector + " -> " + c.endElement + "." + c.endConnector;
  if (start->kind != Causality::output) {
    throw Error(c.where + ": connection " + name + " starts at a connector of kind " + toString(start->kind) +
                ": connections must start at an output");
  }
  if (end->kind != Causality::input) {
    throw Error(c.where + ": connection " + name + " ends at a connector of kind " + toString(end->kind) +
                ": connections must end at an input");
  }
}

void readDefaultExperiment(const Context& ctx, const xmlNode* node, SspSystem& system) {
  const std::string where = at(ctx.file, node) + ": ssd:DefaultExperiment";
  system.startTime = xml::optionalDouble(node, "startTime", where);
  system.stopTime = xml::optionalDouble(node, "stopTime", where);
  for (const xmlNode* child : xml::children(node)) {
    if (!is(child, kSsd, "Annotations")) ctx.unexpected(child, "ssd:DefaultExperiment");
    for (const xmlNode* annotation : xml::children(child)) {
      if (!is(annotation, kSsc, "Annotation") || xml::attributeOr(annotation, "type") != kStepAnnotation) continue;
      for (const xmlNode* e : xml::children(annotation)) {
        if (!xml::isElement(e, "Experiment")) ctx.unexpected(e, "our ssc:Annotation");
        const std::string w = at(ctx.file, e) + ": Experiment";
        system.stepSize = xml::optionalDouble(e, "stepSize", w);
        if (system.stepSize && !(*system.stepSize > 0.0)) ctx.refuse(e, "stepSize must be positive");
      }
    }
  }
}

void readSystem(const Context& ctx, const xmlNode* node, SspSystem& system) {
  system.name = ctx.required(node, "name");
  for (const xmlNode* child : xml::children(node)) {
    if (is(child, kSsd, "Elements")) {
      for (const xmlNode* element : xml::children(child)) {
        if (is(element, kSsd, "Component")) {
          SspComponent c = readComponent(ctx, element);
          if (system.findComponent(c.name) != nullptr) ctx.refuse(element, "two elements named \"" + c.name + "\"");
          system.components.push_back(std::move(c));
        } else if (is(element, kSsd, "System")) {
          ctx.refuse(element, "nested ssd:System \"" + xml::attributeOr(element, "name") +
                                  "\" is not supported (flatten it into the top-level system)");
        } else if (is(element, kSsd, "SignalDictionaryReference")) {
          ctx.refuse(element, "ssd:SignalDictionaryReference is not supported");
        } else {
          ctx.unexpected(element, "ssd:Elements");
        }
      }
    } else if (is(child, kSsd, "Connections")) {
      for (const xmlNode* connection : xml::children(child)) {
        if (!is(connection, kSsd, "Connection")) ctx.unexpected(connection, "ssd:Connections");
        system.connections.push_back(readConnection(ctx, connection));
      }
    } else if (is(child, kSsd, "Connectors")) {
      if (!xml::children(child).empty()) {
        ctx.refuse(child, "connectors of the system itself are not supported: connect the components directly");
      }
    } else if (is(child, kSsd, "ParameterBindings")) {
      system.systemParameters = ssp::readParameterBindings(child, ctx.file, ctx.folder, ctx.rules);
    } else if (is(child, kSsd, "SignalDictionaries")) {
      ctx.refuse(child, "ssd:SignalDictionaries are not supported");
    } else if (!isGraphicsOrAnnotation(child)) {
      ctx.unexpected(child, "ssd:System");
    }
  }
  for (const SspConnection& c : system.connections) checkConnection(system, c);
}

bool looksLikeZip(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, sizeof magic);
  return in.gcount() == 4 && std::memcmp(magic, "PK\x03\x04", 4) == 0;
}

}  // namespace

SspSystem parseSystemStructure(const std::string& text, const std::string& file, const std::filesystem::path& folder,
                               const std::string& archive) {
  const xml::DocPtr doc = xml::parse(text, file);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  const Context ctx{file, folder, {archive.empty(), archive}};
  if (!is(root, kSsd, "SystemStructureDescription")) {
    throw Error(file + ": the root element is " + (root ? qualifiedName(root) : std::string("missing")) +
                ", not ssd:SystemStructureDescription (namespace " + kSsd + ")");
  }
  const std::string version = ctx.required(root, "version");
  if (!version.starts_with("1.")) ctx.refuse(root, "SSP version \"" + version + "\" is not supported (only 1.x)");
  SspSystem system;
  system.file = file;
  bool hasSystem = false;
  for (const xmlNode* child : xml::children(root)) {
    if (is(child, kSsd, "System")) {
      if (hasSystem) ctx.refuse(child, "a second ssd:System");
      hasSystem = true;
      readSystem(ctx, child, system);
    } else if (is(child, kSsd, "DefaultExperiment")) {
      readDefaultExperiment(ctx, child, system);
    } else if (!is(child, kSsd, "Enumerations") && !is(child, kSsd, "Units") && !is(child, kSsd, "Annotations")) {
      ctx.unexpected(child, "ssd:SystemStructureDescription");
    }
  }
  if (!hasSystem) throw Error(file + ": no ssd:System");
  if (system.components.empty()) throw Error(file + ": the system has no components");
  return system;
}

SystemFile readSystemFile(const std::filesystem::path& file, const ExtractLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(file.string() + ": no such file");
  SystemFile result;
  if (looksLikeZip(file)) {
    result.extracted = extractToTempDir(file, limits);
    result.folder = result.extracted->path();
    const std::filesystem::path ssd = result.folder / "SystemStructure.ssd";
    if (!std::filesystem::is_regular_file(ssd, ec)) {
      throw Error(file.string() + ": no SystemStructure.ssd at the root of the archive");
    }
    result.system = parseSystemStructure(ssp::readTextFile(ssd), file.string() + ":SystemStructure.ssd", result.folder,
                                         file.string());
  } else {
    result.folder = std::filesystem::absolute(file).parent_path();
    result.system = parseSystemStructure(ssp::readTextFile(file), file.string(), result.folder, {});
  }
  return result;
}

}  // namespace fmumaster
