#include "scenes/scene_map.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/label_layout.h"
#include "scenes/category.h"
#include "scenes/geom_names.h"
#include "scenes/mujoco_model.h"
#include "scenes/obstacle_field.h"

namespace mjnav::scenes {

Rgb CategoryColor(const std::string& category) {
  static const std::map<std::string, Rgb> kColors = {
      {"Table", {230, 159, 0}},   {"Exit", {213, 94, 0}},     {"Couch", {0, 114, 178}},
      {"Refrigerator", {86, 180, 233}}, {"Sink", {0, 158, 115}}, {"Microwave", {204, 121, 167}},
      {"TV", {90, 60, 160}},      {"Bed", {240, 228, 66}},    {"Chair", {170, 110, 40}},
      {"Toilet", {120, 200, 190}}, {"Bathtub", {150, 210, 240}}, {"Cabinet", {140, 100, 70}},
      {"Stove", {200, 60, 60}},   {"Desk", {160, 130, 90}},   {"Plant", {60, 160, 60}}};
  auto it = kColors.find(category);
  return it == kColors.end() ? Rgb{128, 128, 128} : it->second;
}

Canvas DrawSceneMap(const SceneSpec& spec, const NavGraph& graph, const mjModel* model,
                    double ppm) {
  DataPtr data = MakeData(model);
  const GridParams& grid = spec.grid;
  ObstacleField field(model, data.get(), grid.step_height, grid.agent_height, 0.5, 0.0);
  Rect b = field.bounds();
  const double margin = 0.6;
  // Keep big imported scenes to a readable picture.
  ppm = std::min(ppm, 2400.0 / std::max(b.width(), b.depth()));
  const int header = 34, footer = 26;  // the title above; the legend and the scale bar below
  const int w = std::max(460, static_cast<int>(std::ceil((b.width() + 2 * margin) * ppm)));
  const int h = static_cast<int>(std::ceil((b.depth() + 2 * margin) * ppm)) + header + footer;
  Canvas canvas(w, h, {250, 250, 250});
  auto px = [&](double x, double y) {
    return Eigen::Vector2d((x - b.x0 + margin) * ppm, header + (b.y1 + margin - y) * ppm);
  };
  auto to255 = [](const Rgba& c) {
    return Rgb{static_cast<uint8_t>(std::lround(c[0] * 255)), static_cast<uint8_t>(std::lround(c[1] * 255)),
               static_cast<uint8_t>(std::lround(c[2] * 255))};
  };
  // Floors pale (their colour 70% of the way to white), so furniture stands out on them.
  auto pale = [&](const Rgba& c) {
    Rgb rgb = to255(c);
    for (auto& v : rgb) v = static_cast<uint8_t>(v + (255 - v) * 0.7);
    return rgb;
  };
  for (const Room& r : spec.rooms) {
    Eigen::Vector2d a = px(r.rect.x0, r.rect.y0), c = px(r.rect.x1, r.rect.y1);
    canvas.FillRect(a.x(), c.y(), c.x(), a.y(), pale(r.floor_color));
  }
  // Everything the agent can bump into, coloured by what it belongs to.
  std::vector<int> object_of_geom(model->ngeom, -1);
  std::vector<char> backdrop(size_t(model->ngeom), 0);
  for (int g = 0; g < model->ngeom; ++g) {
    const char* name = mj_id2name(model, mjOBJ_GEOM, g);
    object_of_geom[g] = name ? ObjectIdOfGeom(name) : -1;
    // The bright views behind windows and the exit stand outside the house, wider than their
    // openings: not walls (drawn, they stuck out past the outline).
    backdrop[size_t(g)] = name && IsBackdropGeom(name);
  }
  for (const ObstacleField::Polygon& p : field.polygons()) {
    if (backdrop[size_t(p.geom)]) continue;
    int obj = object_of_geom[p.geom];
    Rgb color = obj >= 0 && obj < static_cast<int>(spec.objects.size())
                    ? CategoryColor(spec.objects[obj].category)
                    : Rgb{70, 70, 75};
    std::vector<Eigen::Vector2d> pts;
    for (const auto& q : p.points) pts.push_back(px(q.x(), q.y()));
    // Vertical faces cut by the band are segments: outline every polygon as well.
    if (pts.size() >= 3) canvas.FillPolygon(pts, color);
    const size_t edges = pts.size() < 2 ? 0 : pts.size() == 2 ? 1 : pts.size();
    for (size_t k = 0; k < edges; ++k) canvas.Line(pts[k], pts[(k + 1) % pts.size()], 1.5, color);
  }
  for (const Wall& wall : spec.walls) {
    if (!BlocksAgent(wall, grid)) continue;  // lintels: the doorways stay open
    std::vector<Eigen::Vector2d> pts;
    for (const Eigen::Vector2d& q : wall.Corners()) pts.push_back(px(q.x(), q.y()));
    canvas.FillPolygon(pts, {70, 70, 75});
  }
  for (int n = 0; n < graph.num_nodes(); ++n) {
    Eigen::Vector2d p = graph.NodePosition(n);
    canvas.FillCircle(px(p.x(), p.y()), std::max(1.5, ppm * 0.04), {40, 90, 200});
  }
  // Labels: the exit first (a marker and white text on red), then objects, then room names,
  // each where it overlaps no earlier one; a label with no free place is left out.
  LabelLayout layout;
  const Rgb exit_red = CategoryColor("Exit");
  for (const SceneObject& o : spec.objects) {
    if (o.category != "Exit") continue;
    Rect f = o.Footprint();
    const Eigen::Vector2d c = px((f.x0 + f.x1) / 2, (f.y0 + f.y1) / 2);
    const double r = std::max(6.0, ppm * 0.22);
    canvas.FillCircle(c, r, exit_red);
    layout.Reserve({c.x() - r, c.y() - r, c.x() + r, c.y() + r});
    const int tw = Canvas::TextWidth("EXIT", 2);
    if (auto box = layout.Place(c, tw + 6, 18)) {
      canvas.FillRect(box->x0, box->y0, box->x1, box->y1, exit_red);
      canvas.Text(box->x0 + 3, box->y0 + 2, "EXIT", {255, 255, 255}, 2);
    }
  }
  for (const SceneObject& o : spec.objects) {
    if (o.category == "Exit") continue;
    Rect f = o.Footprint();
    const Eigen::Vector2d c = px((f.x0 + f.x1) / 2, (f.y0 + f.y1) / 2);
    const int tw = Canvas::TextWidth(o.category);
    if (auto box = layout.Place(c, tw + 4, 11)) {
      canvas.FillRect(box->x0, box->y0, box->x1, box->y1, {255, 255, 255});
      canvas.Text(box->x0 + 2, box->y0 + 1, o.category, {0, 0, 0});
    }
  }
  for (const Room& r : spec.rooms) {
    std::string name = r.type;
    std::replace(name.begin(), name.end(), '_', ' ');
    name += " " + std::to_string(r.id);
    const Eigen::Vector2d c = px((r.rect.x0 + r.rect.x1) / 2, (r.rect.y0 + r.rect.y1) / 2);
    const int tw = Canvas::TextWidth(name, 2);
    if (auto box = layout.Place(c + Eigen::Vector2d(0, ppm * 0.5), tw, 16))
      canvas.Text(box->x0, box->y0 + 1, name, {90, 90, 100}, 2);
  }
  std::string title = spec.name + "  (" + spec.kind + ", " + std::to_string(spec.rooms.size()) +
                      " rooms, " + std::to_string(graph.num_nodes()) + " navigable nodes, cell " +
                      std::to_string(grid.cell).substr(0, 4) + " m)";
  canvas.Text(8, 8, title, {0, 0, 0}, Canvas::TextWidth(title, 2) + 16 <= w ? 2 : 1);
  // Legend, bottom left: what the dots, the disc and the dark bars are.
  canvas.FillRect(0, h - footer, w, h, {250, 250, 250});
  const double ly = h - footer / 2.0;
  double lx = 10;
  canvas.FillCircle({lx, ly}, std::max(2.0, ppm * 0.04), {40, 90, 200});
  canvas.Text(lx + 8, ly - 4, "navigable node", {0, 0, 0});
  lx += 18 + Canvas::TextWidth("navigable node");
  canvas.FillCircle({lx, ly}, 6, exit_red);
  canvas.Text(lx + 10, ly - 4, "exit", {0, 0, 0});
  lx += 22 + Canvas::TextWidth("exit");
  canvas.FillRect(lx - 4, ly - 2, lx + 10, ly + 2, {70, 70, 75});
  canvas.Text(lx + 16, ly - 4, "wall or obstacle (doorways open)", {0, 0, 0});
  // Scale bar: 1 m, bottom right.
  canvas.FillRect(w - 8 - ppm, h - 8, w - 8, h - 4, {0, 0, 0});
  canvas.Text(w - 8 - ppm, h - 18, "1 m", {0, 0, 0});
  return canvas;
}

}  // namespace mjnav::scenes
