#include "cli/validators.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/shell_words.h"

namespace mjnav::cli {
namespace {

// The whole string as a double, or false.
bool ParseDouble(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

// "" when `text` is a finite number (into `value`), else the problem.
std::string FiniteNumber(const std::string& text, double& value) {
  if (!ParseDouble(text, value) || !std::isfinite(value)) return "'" + text + "' is not a finite number";
  return "";
}

}  // namespace

CLI::Validator FiniteRange(double min, double max) {
  std::ostringstream description;
  description << "FLOAT in [" << min << " - " << max << "]";
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        double v = 0;
        if (std::string problem = FiniteNumber(text, v); !problem.empty()) return problem;
        if (v < min || v > max) {
          std::ostringstream out;
          out << "Value " << text << " not in range [" << min << " - " << max << "]";
          return out.str();
        }
        return "";
      },
      description.str());
}

CLI::Validator FinitePositive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (std::string problem = FiniteNumber(text, v); !problem.empty()) return problem;
        if (!(v > 0)) return "Value " + text + " is not positive";
        return "";
      },
      "POSITIVE");
}

CLI::Validator SeedNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        bool digits = !text.empty() && text.size() <= 20;
        for (char c : text) digits = digits && c >= '0' && c <= '9';
        if (!digits) return "'" + text + "' is not a seed (an integer in [0, 2^64 - 1])";
        errno = 0;
        std::strtoull(text.c_str(), nullptr, 10);
        if (errno == ERANGE) return "'" + text + "' is larger than 2^64 - 1";
        return "";
      },
      "UINT64");
}

CLI::Option* AddForceFlag(CLI::App& cmd, bool& force, const std::string& what) {
  return cmd.add_flag("--force", force, "replace " + what + " (refused without it, so no results are lost by a rerun)");
}

std::string CommandLineOf(const CLI::App& cmd) {
  std::vector<std::string> words;
  for (const CLI::App* app = &cmd; app != nullptr; app = app->get_parent())
    words.insert(words.begin(), app->get_parent() ? app->get_name() : std::string("mjnav"));
  for (const bool positional : {true, false})
    for (const CLI::Option* opt : cmd.get_options()) {
      if (opt->count() == 0 || opt->get_positional() != positional || opt->get_name() == "--help") continue;
      if (opt->get_type_size() == 0) {  // a flag
        words.push_back(opt->get_name());
        continue;
      }
      for (const std::string& value : opt->results()) {
        if (!positional) words.push_back(opt->get_name());
        words.push_back(value);
      }
    }
  return ShellCommand(words);
}

}  // namespace mjnav::cli
