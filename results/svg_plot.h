#pragma once
// Line plots as SVG (opens in any browser): one line per curve, a band of +- one standard
// deviation where there are several seeds, axes with ticks, a legend.

#include <string>
#include <vector>

#include "results/curves.h"

namespace mjnav::results {

struct PlotLabels {
  std::string title, x, y;
  double y_max = 100;
};

std::string LinePlotSvg(const std::vector<Curve>& curves, const PlotLabels& labels);

/// Colour of the i-th series (Okabe-Ito, colour-blind safe), "#rrggbb".
std::string SeriesColour(size_t i);

/// `text` with &, <, > and " escaped for SVG/XML.
std::string XmlEscape(const std::string& text);

}  // namespace mjnav::results
