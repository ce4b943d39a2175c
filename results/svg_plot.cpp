#include "results/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/text_sinks.h"

namespace mjnav::results {

std::string SeriesColour(size_t i) {
  static const char* colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"};
  return colours[i % 8];
}

std::string XmlEscape(const std::string& text) { return HtmlText(text); }

namespace {

std::string Format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

/// About five round tick values covering [lo, hi].
std::vector<double> Ticks(double lo, double hi) {
  double span = std::max(hi - lo, 1e-9), raw = span / 5, mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9; v += step) t.push_back(std::abs(v) < 1e-12 ? 0 : v);
  return t;
}

}  // namespace

std::string LinePlotSvg(const std::vector<Curve>& curves, const PlotLabels& labels) {
  const double w = 640, h = 400, left = 64, right = 170, top = 40, bottom = 56;
  const double pw = w - left - right, ph = h - top - bottom;
  double x_lo = 0, x_hi = 1;
  bool first = true;
  for (const auto& c : curves)
    for (double x : c.x) {
      x_lo = first ? x : std::min(x_lo, x);
      x_hi = first ? x : std::max(x_hi, x);
      first = false;
    }
  if (x_hi <= x_lo) x_hi = x_lo + 1;
  auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * pw; };
  auto py = [&](double y) { return top + ph - std::clamp(y / labels.y_max, 0.0, 1.0) * ph; };
  std::string s = Format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" viewBox=\"0 0 %g %g\" "
                         "font-family=\"sans-serif\" font-size=\"12\">\n", w, h, w, h);
  s += Format("<rect width=\"%g\" height=\"%g\" fill=\"white\"/>\n", w, h);
  s += Format("<text x=\"%g\" y=\"24\" font-size=\"14\" text-anchor=\"middle\">", left + pw / 2) + XmlEscape(labels.title) + "</text>\n";
  for (double t : Ticks(0, labels.y_max)) {
    s += Format("<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>\n", left, py(t), left + pw, py(t));
    s += Format("<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%g</text>\n", left - 6, py(t) + 4, t);
  }
  for (double t : Ticks(x_lo, x_hi)) {
    s += Format("<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>\n", px(t), top, px(t), top + ph);
    s += Format("<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%g</text>\n", px(t), top + ph + 18, t);
  }
  s += Format("<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" stroke=\"#444\"/>\n", left, top, pw, ph);
  s += Format("<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">", left + pw / 2, h - 14) + XmlEscape(labels.x) + "</text>\n";
  s += Format("<text transform=\"translate(18 %g) rotate(-90)\" text-anchor=\"middle\">", top + ph / 2) + XmlEscape(labels.y) +
       "</text>\n";
  for (size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    const std::string colour = SeriesColour(i);
    bool band = false;
    for (double v : c.std) band |= v > 0;
    if (band) {
      std::string pts;
      for (size_t k = 0; k < c.x.size(); ++k) pts += Format("%.1f,%.1f ", px(c.x[k]), py(c.mean[k] + c.std[k]));
      for (size_t k = c.x.size(); k-- > 0;) pts += Format("%.1f,%.1f ", px(c.x[k]), py(c.mean[k] - c.std[k]));
      s += "<polygon points=\"" + pts + "\" fill=\"" + colour + "\" fill-opacity=\"0.2\" stroke=\"none\"/>\n";
    }
    std::string pts;
    for (size_t k = 0; k < c.x.size(); ++k) pts += Format("%.1f,%.1f ", px(c.x[k]), py(c.mean[k]));
    s += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"/>\n";
    const double ly = top + 10 + 20 * double(i);
    s += Format("<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke-width=\"3\" ", left + pw + 12, ly, left + pw + 36, ly) +
         "stroke=\"" + colour + "\"/>\n";
    s += Format("<text x=\"%g\" y=\"%g\">", left + pw + 42, ly + 4) + XmlEscape(c.agent) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace mjnav::results
