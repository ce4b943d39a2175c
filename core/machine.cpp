#include "core/machine.h"

#include <algorithm>
#include <fstream>
#include <thread>

namespace mjnav {

MachineInfo ThisMachine() {
  MachineInfo m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      m.cpu = line.substr(line.find(':') + 2);
      break;
    }
  m.cpus = std::max(1u, std::thread::hardware_concurrency());
  return m;
}

}  // namespace mjnav
