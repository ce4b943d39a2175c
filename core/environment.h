#pragma once
// Environment variables as values: what the cluster says about this process (Slurm's array
// and task variables, torch.distributed's ranks), read once and checked with errors that name
// the variable.

#include <initializer_list>
#include <map>
#include <string>

namespace mjnav {

using Environment = std::map<std::string, std::string>;

/// Those of `names` that are set.
Environment ReadEnvironment(std::initializer_list<const char*> names);

/// `name`'s value as a whole number in [min, max], else fails naming the variable and the range.
long long EnvironmentNumber(const Environment& env, const std::string& name, long long min, long long max);

}  // namespace mjnav
