#include "cli/flag_suggestion.h"

#include <algorithm>
#include <sstream>
#include <vector>

namespace mjnav::cli {

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

namespace {

/// The subcommand the command line reached: the deepest one that was parsed.
const CLI::App* Deepest(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->parsed()) return Deepest(*sub);
  return &app;
}

}  // namespace

std::string FlagSuggestion(const CLI::App& app, const CLI::Error& error) {
  const CLI::App* cmd = Deepest(app);
  // The flags it did not know: an ExtrasError names them; another error (a required flag
  // missing, found first) leaves them among the subcommand's remaining arguments.
  std::vector<std::string> unknown;
  const std::string text = error.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&error) && text.find(": ") != std::string::npos) {
    std::istringstream words(text.substr(text.find(": ") + 2));
    for (std::string word; words >> word;) unknown.push_back(word);
  } else {
    unknown = cmd->remaining();
  }
  std::vector<std::string> names;
  for (const CLI::App* a = cmd; a; a = a->get_parent())
    for (const CLI::Option* o : a->get_options())
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  for (const std::string& word : unknown) {
    if (word.rfind("--", 0) != 0) continue;
    const std::string flag = word.substr(0, word.find('='));
    std::string best;
    size_t best_distance = std::string::npos;
    for (const std::string& n : names) {
      const size_t d = EditDistance(flag, n);
      if (d < best_distance) best = n, best_distance = d;
    }
    // Near: a few letters off, in proportion to the name (not every short flag is a typo of another).
    if (!best.empty() && best_distance <= std::max<size_t>(2, flag.size() / 4)) return " (" + flag + ": did you mean " + best + "?)";
  }
  return "";
}

}  // namespace mjnav::cli
