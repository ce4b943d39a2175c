#pragma once
// Which parts of an imported mesh are objects (furniture, appliances) and of what category:
// the user's rules (--objects FILE) first, then built-in names (IFC furnishing classes and the
// words of node names, see MapImportedName). Everything else is structure.

#include <filesystem>
#include <string>
#include <vector>

#include "scenes/mesh.h"
#include "scenes/user_pattern.h"

namespace mjnav::scenes {

struct ObjectRule {
  UserPattern pattern;   ///< searched, case-insensitive, in node and material names
  std::string category;  ///< one of Categories()
};

/// --objects FILE: [{"match": "REGEX", "category": "Couch"}, ...] (RE2 syntax), first match wins. Errors
/// name the file and the entry.
std::vector<ObjectRule> ReadObjectRules(const std::filesystem::path& file);

/// A node's own name: an IFC element's name without its class and GlobalId
/// ("IfcFurnishingElement_Sessel_1mwKshkEb8JAIvCZ34jqx8" -> "Sessel"), else the node name.
std::string NodeDisplayName(const std::string& node);

struct PartClass {
  bool object = false;   ///< an object (its node becomes one), not structure
  std::string category;  ///< "" when it is an object of no known category
};

PartClass ClassifyPart(const MeshPart& part, const std::vector<ObjectRule>& rules);

}  // namespace mjnav::scenes
