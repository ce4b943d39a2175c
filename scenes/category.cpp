#include "scenes/category.h"

#include <algorithm>
#include <cctype>
#include <regex>

namespace mjnav::scenes {
namespace {

struct Rule {
  const char* category;
  const char* pattern;  // ECMAScript regex over the lower-cased name, matched in full
};

// First matching rule wins. Exclusions come before the rule they protect.
const Rule kRules[] = {
    // Not furniture of their look-alike category.
    {"", ".*\\b(tennis|remote|fan|lamp|light|plug|socket|switch|brush|paper|tissue|dispenser|"
         "holder|hanger|clothes|towel|mat|bag|model|toy|game|house|hut|swing|pool|football|"
         "trestles|clock|frame|printer|phone|cup|bottle|box|tray)\\b.*"},
    {"Exit", "(exterior |front |entrance )?door|double door( with panes)?|glass door"},
    {"TV", "(wall flat )?tv( 16:9)?|television|flat screen|tv set"},
    {"Microwave", "microwave( oven)?"},
    {"Refrigerator", "(large )?(fridge|refrigerator)( freezer)?"},
    {"Sink", ".*\\b(sink|washbasin|basin|lavatory|vanity)\\b.*"},
    {"Toilet", "toilets?( unit)?|wc"},
    {"Bathtub", ".*\\b(bath|bathtub)\\b"},
    {"Couch", ".*\\b(sofa|couch)\\b.*"},
    {"Bed", "(double |single |iron |child |baby |bunk |captain's |mezzanine |day )?bed|crib"},
    {"Cabinet", ".*\\b(cabinet|cupboard|wardrobe|bookcase|shelves|dresser|chest of drawers|"
                "tv stand|bedside table|dressing table|sideboard|buffet)\\b.*"},
    {"Table", "((coffee|glass|wooden|round|oak|dining|kitchen|cafe|bar|rattan|black|folding|"
              "wooden teak|wooden alder|square|low) )?table( with tablecloth)?"},
    {"Chair", "((oak|cafe|bar|folding|teck|osaka|ryokan|plastic|relax|modern|winchester|"
              "rattan|office) )?(chair|armchair|stool)( with cushion)?"},
    {"Stove", ".*\\b(stove|cooker|oven|cooktop)\\b.*"},
    {"Desk", ".*\\bdesk\\b"},
    {"Plant", ".*\\b(plant|ficus|yucca|bamboo|orchids|spathiphyllum|bonsai tree)\\b"},
};

// Sweet Home 3D categories that never hold furniture of an indoor house.
bool IsExcludedSourceCategory(const std::string& c) {
  return c == "Characters" || c == "Vehicles" || c == "Exterior" || c == "Staircases" ||
         c == "Lights";
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

const std::vector<std::string>& Categories() {
  static const std::vector<std::string> kCategories = {
      "Table", "Exit",  "Couch",   "Refrigerator", "Sink",  "Microwave", "TV",   "Bed",
      "Chair", "Toilet", "Bathtub", "Cabinet",      "Stove", "Desk",      "Plant"};
  return kCategories;
}

bool IsCategory(const std::string& category) {
  const auto& all = Categories();
  return std::find(all.begin(), all.end(), category) != all.end();
}

std::string MapSweetHomeCategory(const std::string& name, const std::string& sh3d_category,
                                 bool door_or_window) {
  if (IsExcludedSourceCategory(sh3d_category)) return "";
  static const std::vector<std::pair<std::string, std::regex>> kCompiled = [] {
    std::vector<std::pair<std::string, std::regex>> out;
    for (const Rule& r : kRules) out.emplace_back(r.category, std::regex(r.pattern));
    return out;
  }();
  const std::string lower = Lower(name);
  for (const auto& [category, pattern] : kCompiled) {
    if (!std::regex_match(lower, pattern)) continue;
    // A door must be a door model; windows and garage doors never are exits.
    if (category == "Exit" && !door_or_window) return "";
    return category;
  }
  return "";
}

std::string MapImportedName(const std::string& name) {
  // Lower case, umlauts spelt out (UTF-8), anything else but letters a space.
  std::string text = " ";
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (c == 0xC3 && i + 1 < name.size()) {
      const unsigned char d = static_cast<unsigned char>(name[++i]);
      text += d == 0xA4 || d == 0x84 ? "ae" : d == 0xB6 || d == 0x96 ? "oe" : d == 0xBC || d == 0x9C ? "ue" : d == 0x9F ? "ss" : " ";
    } else {
      text += std::isalpha(c) ? char(std::tolower(c)) : ' ';
    }
  }
  text += " ";
  // First match wins: desks before tables, armchairs before chairs. English words are matched
  // whole ("bath" is not "bathroom"); German stems anywhere in a compound.
  static const std::vector<std::pair<std::string, std::regex>> kRules = [] {
    const std::pair<const char*, const char*> rules[] = {
        {"Refrigerator", " (fridge|refrigerator|freezer)s? |kuehlschrank"},
        {"Microwave", " microwaves? |mikrowelle"},
        {"TV", " (tv|television|tvs) |fernseher"},
        {"Sink", " (sink|washbasin|basin|lavatory)s? |waschbecken|spuele|waschtisch"},
        {"Toilet", " (toilet|wc|lavatory pan)s? "},
        {"Bathtub", " (bathtub|bath tub|tub)s? |badewanne"},
        {"Couch", " (sofa|couch|settee)s? "},
        {"Bed", " beds? |bett"},
        {"Desk", " desks? |schreibtisch|buerotisch"},
        {"Stove", " (stove|oven|cooker|cooktop|hob)s? |herd "},
        {"Cabinet", " (cabinet|cupboard|wardrobe|shelf|shelves|bookcase|dresser)s? |schrank|kuechenschr|regal|kommode"},
        {"Table", " tables? |tisch"},
        {"Chair", " (chair|armchair|stool)s? |stuhl|sessel|hocker"},
        {"Plant", " plants? |pflanze"},
        {"Exit", " (front|entrance|exterior) doors? |haustuer|eingangstuer"},
    };
    std::vector<std::pair<std::string, std::regex>> out;
    for (const auto& [category, pattern] : rules) out.emplace_back(category, std::regex(pattern));
    return out;
  }();
  for (const auto& [category, pattern] : kRules)
    if (std::regex_search(text, pattern)) return category;
  return "";
}

}  // namespace mjnav::scenes
