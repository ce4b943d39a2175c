#pragma once
// mjnav's object categories and the mapping from Sweet Home 3D catalog names to them.

#include <string>
#include <vector>

namespace mjnav::scenes {

/// The categories mjnav knows, in a fixed order (the paper's targets first).
const std::vector<std::string>& Categories();
/// True if `category` is one of Categories().
bool IsCategory(const std::string& category);

/// Maps a Sweet Home 3D furniture entry to a category, or "" when it is none of ours.
/// The rules look at whole words of the name ("Washbasin" is a Sink, "Table tennis bat" is
/// not a Table) and at the Sweet Home 3D category (people, vehicles and garden items are
/// never furniture of a house).
std::string MapSweetHomeCategory(const std::string& name, const std::string& sh3d_category,
                                 bool door_or_window);

/// Maps a free-form part name of an imported model (a scene node such as "Sofa_01", an IFC
/// element's name such as "Doppelbett" or "Kuechenschrank") to a category, or "": English
/// words, and the German stems BIM exports of German houses use (Bett, Tisch, Schrank, ...).
std::string MapImportedName(const std::string& name);

}  // namespace mjnav::scenes
