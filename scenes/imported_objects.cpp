#include "scenes/imported_objects.h"

#include <regex>

#include "core/error.h"
#include "core/json_io.h"
#include "core/text_sinks.h"
#include "scenes/category.h"

namespace mjnav::scenes {

std::vector<ObjectRule> ReadObjectRules(const std::filesystem::path& file) {
  Json j = ReadJsonFile(file);
  JsonField root(j, file.string());
  if (!j.is_array()) root.Fail("expected [{\"match\": \"REGEX\", \"category\": \"Couch\"}, ...]");
  std::vector<ObjectRule> rules;
  for (size_t i = 0; i < root.Size(); ++i) {
    JsonField r = root[i];
    r.AllowOnly({"match", "category"});
    ObjectRule rule;
    rule.category = r["category"].String();
    if (!IsCategory(rule.category)) r["category"].Fail("'" + PrintableText(rule.category) + "' is not a category of mjnav");
    rule.pattern = UserPattern(r["match"].String(), file.string() + ": " + r["match"].path());
    rules.push_back(std::move(rule));
  }
  return rules;
}

std::string NodeDisplayName(const std::string& node) {
  if (node.rfind("Ifc", 0) != 0) return node;
  const size_t first = node.find('_'), last = node.rfind('_');
  // IFC GlobalIds are 22 characters.
  if (first == std::string::npos || last <= first || node.size() - last - 1 != 22) return node;
  return node.substr(first + 1, last - first - 1);
}

PartClass ClassifyPart(const MeshPart& part, const std::vector<ObjectRule>& rules) {
  for (const auto& r : rules)
    if (r.pattern.Search(part.node) || r.pattern.Search(part.material))
      return {true, r.category};
  // IFC's furniture and appliance classes are objects even under names of no category.
  static const std::regex kIfcObject("^Ifc(FurnishingElement|Furniture|SanitaryTerminal|ElectricAppliance|"
                                     "FlowTerminal|SystemFurnitureElement)_");
  const bool ifc_object = std::regex_search(part.node, kIfcObject);
  // Other IFC elements (walls, slabs, doors, stairs) are structure whatever their names say.
  if (part.node.rfind("Ifc", 0) == 0 && !ifc_object) {
    std::string category = MapImportedName(NodeDisplayName(part.node));
    return category == "Exit" ? PartClass{true, category} : PartClass{};
  }
  std::string category = MapImportedName(NodeDisplayName(part.node));
  return {ifc_object || !category.empty(), category};
}

}  // namespace mjnav::scenes
