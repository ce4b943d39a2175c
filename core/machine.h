#pragma once
// What machine a result was measured on, for run records (bench's run_info.json, a study's page).

#include <string>

namespace mjnav {

struct MachineInfo {
  std::string cpu = "unknown CPU";  ///< /proc/cpuinfo's first "model name"
  unsigned cpus = 1;                ///< hardware threads, at least 1
};

MachineInfo ThisMachine();

}  // namespace mjnav
