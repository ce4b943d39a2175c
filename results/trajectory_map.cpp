#include "results/trajectory_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/label_layout.h"
#include "results/svg_plot.h"

namespace mjnav::results {

namespace {

std::string Format(const char* fmt, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e);
  return buf;
}

struct Frame {
  double x0 = 0, y1 = 0, ppm = 60;
  double X(double x) const { return (x - x0) * ppm; }
  double Y(double y) const { return (y1 - y) * ppm; }  // SVG y grows downwards
};

/// A view marker: a disc with an arrow along the heading.
std::string ViewMarker(const Frame& f, const Eigen::Vector2d& p, double heading_deg, const std::string& colour) {
  const double a = heading_deg * M_PI / 180, len = 0.45;
  std::string s = Format("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"7\" ", f.X(p.x()), f.Y(p.y())) + "fill=\"" + colour + "\"/>\n";
  s += Format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke-width=\"3\" ", f.X(p.x()), f.Y(p.y()),
              f.X(p.x() + len * std::cos(a)), f.Y(p.y() + len * std::sin(a))) +
       "stroke=\"" + colour + "\"/>\n";
  return s;
}

}  // namespace

std::string TrajectoryMapSvg(const dataset::Dataset& d, const benchmark::Task& task, const std::vector<AgentPath>& paths,
                             const MapLabels& labels, const WallPolygons* wall_polygons) {
  // Bounds over the nodes and the objects, 0.6 m margin.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : d.node_position) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (const auto& o : d.objects) {
    const double r = 0.5 * std::hypot(o.size.x(), o.size.y());
    lo = lo.cwiseMin(o.position.head<2>() - Eigen::Vector2d(r, r));
    hi = hi.cwiseMax(o.position.head<2>() + Eigen::Vector2d(r, r));
  }
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  lo -= Eigen::Vector2d(0.6, 0.6);
  hi += Eigen::Vector2d(0.6, 0.6);
  Frame f;
  f.ppm = std::clamp(900.0 / std::max(hi.x() - lo.x(), hi.y() - lo.y()), 20.0, 80.0);
  f.x0 = lo.x();
  f.y1 = hi.y();
  const double w = (hi.x() - lo.x()) * f.ppm, map_h = (hi.y() - lo.y()) * f.ppm;
  const double legend = 30 + 24 * double(paths.size() + 2), h = map_h + legend;
  std::string s = Format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                         "font-family=\"sans-serif\" font-size=\"16\">\n", w, h, w, h);
  s += Format("<rect width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", w, h);
  // Objects: footprints, rotated by their yaw; their labels after the markers, below.
  for (const auto& o : d.objects) {
    const double cx = f.X(o.position.x()), cy = f.Y(o.position.y());
    const double ow = std::max(o.size.x(), 0.05) * f.ppm, od = std::max(o.size.y(), 0.05) * f.ppm;
    s += Format("<g transform=\"translate(%.1f %.1f) rotate(%.1f)\">", cx, cy, -o.yaw_deg);
    s += Format("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#e8dcc8\" stroke=\"#a89070\"/></g>\n",
                -ow / 2, -od / 2, ow, od);
  }
  if (wall_polygons != nullptr && !wall_polygons->empty()) {
    // The scene's own walls.
    std::string walls;
    for (const auto& poly : *wall_polygons) {
      for (size_t k = 0; k < poly.size(); ++k)
        walls += Format(k == 0 ? "M%.1f %.1f" : "L%.1f %.1f", f.X(poly[k].x()), f.Y(poly[k].y()));
      walls += "Z";
    }
    s += "<path d=\"" + walls + "\" fill=\"#444\" stroke=\"#444\" stroke-width=\"0.5\"/>\n";
  } else if (!d.node_lattice.empty()) {
    // Walls and obstacles: a tick halfway along every blocked forward move of the lattice.
    std::string walls;
    const double half = 0.5 * d.grid.cell;
    for (int st = 0; st < d.num_states(); ++st) {
      if (d.next[st][kMoveForward] >= 0) continue;
      const double a = d.heading_deg[st] * M_PI / 180;
      const Eigen::Vector2d dir(std::cos(a), std::sin(a)), side(-dir.y(), dir.x());
      const Eigen::Vector2d c = d.node_position[d.node[st]] + half * dir;
      const Eigen::Vector2d p = c + half * side, q = c - half * side;
      walls += Format("M%.1f %.1fL%.1f %.1f", f.X(p.x()), f.Y(p.y()), f.X(q.x()), f.Y(q.y()));
    }
    s += "<path d=\"" + walls + "\" stroke=\"#333\" stroke-width=\"3\" stroke-linecap=\"round\"/>\n";
  }
  for (const auto& p : d.node_position)
    s += Format("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.8\" fill=\"#999\"/>\n", f.X(p.x()), f.Y(p.y()));
  // Goal region, paths, start and target on top.
  const Eigen::Vector2d target = d.position[task.target].head<2>(), start = d.position[task.start].head<2>();
  if (labels.goal_radius > 0)
    s += Format("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"#D55E00\" fill-opacity=\"0.12\" stroke=\"#D55E00\" "
                "stroke-dasharray=\"4 3\"/>\n", f.X(target.x()), f.Y(target.y()), labels.goal_radius * f.ppm);
  for (size_t i = 0; i < paths.size(); ++i) {
    // Side by side where paths share edges: about a stroke's width apart on the page.
    const double off = (double(i) - 0.5 * double(paths.size() - 1)) * 3.0 / f.ppm;
    std::string pts;
    for (int st : paths[i].states) {
      const Eigen::Vector2d p = d.position[st].head<2>() + Eigen::Vector2d(off, off);
      pts += Format("%.1f,%.1f ", f.X(p.x()), f.Y(p.y()));
    }
    s += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + SeriesColour(i) +
         "\" stroke-width=\"2.5\" stroke-opacity=\"0.85\" stroke-linejoin=\"round\"/>\n";
    const Eigen::Vector2d end = d.position[paths[i].states.back()].head<2>() + Eigen::Vector2d(off, off);
    s += Format("<rect x=\"%.1f\" y=\"%.1f\" width=\"8\" height=\"8\" ", f.X(end.x()) - 4, f.Y(end.y()) - 4) + "fill=\"" +
         SeriesColour(i) + "\"/>\n";
  }
  s += ViewMarker(f, start, d.heading_deg[task.start], "#009E73");
  s += ViewMarker(f, target, d.heading_deg[task.target], "#D55E00");
  // Object labels where they overlap neither each other nor the start and target markers.
  LabelLayout layout;
  for (const Eigen::Vector2d& p : {start, target})
    layout.Reserve({f.X(p.x()) - 9, f.Y(p.y()) - 9, f.X(p.x()) + 9, f.Y(p.y()) + 9});
  for (const auto& o : d.objects) {
    const double width = 8.1 * double(o.category.size()) + 6;  // sans-serif at 14 px
    if (auto box = layout.Place({f.X(o.position.x()), f.Y(o.position.y())}, width, 17))
      s += Format("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" fill=\"#6b5a40\" font-size=\"14\">",
                  (box->x0 + box->x1) / 2, box->y1 - 2) +
           XmlEscape(o.category) + "</text>\n";
  }
  // Legend below the map.
  double y = map_h + 22;
  s += Format("<text x=\"8\" y=\"%.0f\" font-size=\"18\">", y) + XmlEscape(labels.title) + "</text>\n";
  y += 24;
  s += Format("<circle cx=\"14\" cy=\"%.0f\" r=\"7\" fill=\"#009E73\"/><text x=\"28\" y=\"%.0f\">start</text>", y - 5, y);
  s += Format("<circle cx=\"94\" cy=\"%.0f\" r=\"7\" fill=\"#D55E00\"/><text x=\"108\" y=\"%.0f\">", y - 5, y) +
       XmlEscape(labels.goal.empty() ? "target view" : labels.goal) + "</text>\n";
  for (size_t i = 0; i < paths.size(); ++i) {
    y += 24;
    s += Format("<line x1=\"8\" y1=\"%.0f\" x2=\"28\" y2=\"%.0f\" stroke-width=\"3\" ", y - 5, y - 5) + "stroke=\"" +
         SeriesColour(i) + "\"/>";
    char steps[64];
    std::snprintf(steps, sizeof steps, " (%zu actions, %s)", paths[i].states.size() - 1,
                  paths[i].success ? "success" : "failure");
    s += Format("<text x=\"36\" y=\"%.0f\">", y) + XmlEscape(paths[i].agent + steps) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace mjnav::results
