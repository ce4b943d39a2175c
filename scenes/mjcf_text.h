#pragma once
// Number and attribute formatting shared by the MJCF writers: deterministic, no "-0".

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "scenes/mesh.h"

namespace mjnav::scenes {

inline std::string Num(double v) {
  if (std::fabs(v) < 1e-12) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

inline std::string Vec(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + Num(v);
  return out;
}

inline std::string ColorAttr(const Rgba& c) { return Vec({c[0], c[1], c[2], c[3]}); }

}  // namespace mjnav::scenes
