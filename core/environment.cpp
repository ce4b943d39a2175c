#include "core/environment.h"

#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace mjnav {

Environment ReadEnvironment(std::initializer_list<const char*> names) {
  Environment env;
  for (const char* name : names)
    if (const char* value = std::getenv(name)) env[name] = value;
  return env;
}

long long EnvironmentNumber(const Environment& env, const std::string& name, long long min, long long max) {
  const std::string& text = env.at(name);
  std::istringstream in(text);
  long long value = 0;
  std::string rest;
  in >> value;
  MJNAV_CHECK(!in.fail() && !(in >> rest) && value >= min && value <= max,
              name << "=" << text << ": expected a whole number from " << min << " to " << max);
  return value;
}

}  // namespace mjnav
