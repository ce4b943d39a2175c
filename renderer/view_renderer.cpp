#include "renderer/view_renderer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "scenes/geom_names.h"
#include "renderer/render_lod.h"
#include "scenes/mujoco_model.h"

namespace mjnav::renderer {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMinSize = 16;
constexpr int kMaxSize = 512;
// Largest framebuffer side used for tiles; llvmpipe allows 16384.
constexpr int kMaxFramebuffer = 4096;
// Lamps lit per view besides the headlight: the nearest, as each costs every vertex (OpenGL
// 1.x guarantees 8 in all).
constexpr int kLampsPerView = 2;

}  // namespace

void RenderOptions::Validate() const {
  MJNAV_CHECK(width >= kMinSize && width <= kMaxSize,
              "width: " << width << " is out of range [" << kMinSize << ", " << kMaxSize << "]");
  MJNAV_CHECK(height >= kMinSize && height <= kMaxSize,
              "height: " << height << " is out of range [" << kMinSize << ", " << kMaxSize << "]");
  MJNAV_CHECK(fov_deg > 0 && fov_deg < 180, "fov_deg: " << fov_deg << " is not in (0, 180)");
  MJNAV_CHECK(box_quads >= 0, "box_quads: " << box_quads << " is negative");
  MJNAV_CHECK(lod_pixels >= 0, "lod_pixels: " << lod_pixels << " is negative");
  MJNAV_CHECK(max_tiles >= 1, "max_tiles: " << max_tiles << " is not positive");
  MJNAV_CHECK(modalities.rgb || modalities.depth || modalities.semantic,
              "modalities: none selected");
}

RenderOptions RenderOptions::Naive(int width, int height, dataset::Modalities modalities) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.modalities = modalities;
  o.shadows = true;
  o.reflections = true;
  o.max_tiles = 1;
  o.cull = false;
  o.lod_pixels = 0;
  o.box_quads = 0;
  return o;
}

struct ViewRenderer::Gl {
  scenes::ModelPtr model;
  scenes::DataPtr data;
  mjvOption option;
  mjvScene scene;
  mjrContext context;
  std::vector<mjvGeom> geoms;         // the static scene, all geoms
  std::vector<mjvLight> lights;       // the model's lights, headlight excepted
  int first_light = 0;                // 1 when scene.lights[0] is the headlight
  std::vector<Bounds3> bounds;        // per segmentation id
  std::vector<uint8_t> cullable;      // per segmentation id; planes are never culled
  std::vector<int32_t> label_of_segid;
  std::vector<unsigned char> rgb;     // framebuffer read-back, bottom row first
  std::vector<float> depth;
  std::vector<std::vector<uint8_t>> seen;  // per tile: segmentation ids in view
  double tan_half_x = 1, tan_half_y = 1;

  ~Gl() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
};

namespace {

/// World bounds of a geom after kinematics: exact for boxes and meshes, the bounding sphere's
/// box otherwise.
Bounds3 GeomBounds(const mjModel* m, const mjData* d, int g) {
  Eigen::Vector3d pos(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  Eigen::Matrix3d rot;
  for (int i = 0; i < 9; ++i) rot(i / 3, i % 3) = d->geom_xmat[9 * g + i];
  Bounds3 b;
  b.min = b.max = pos;
  auto grow = [&](const Eigen::Vector3d& local) {
    Eigen::Vector3d p = rot * local + pos;
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  };
  if (m->geom_type[g] == mjGEOM_BOX) {
    const mjtNum* s = m->geom_size + 3 * g;
    for (int k = 0; k < 8; ++k)
      grow({k & 1 ? s[0] : -s[0], k & 2 ? s[1] : -s[1], k & 4 ? s[2] : -s[2]});
  } else if (m->geom_type[g] == mjGEOM_MESH) {
    int mesh = m->geom_dataid[g];
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      grow({p[0], p[1], p[2]});
    }
  } else {
    Eigen::Vector3d r = Eigen::Vector3d::Constant(m->geom_rbound[g]);
    b.min = pos - r;
    b.max = pos + r;
  }
  return b;
}

}  // namespace

ViewRenderer::ViewRenderer(GlContext& gl, const mjModel* model, const RenderOptions& options,
                           const RoomPortals* portals)
    : gl_(gl), options_(options), portals_(portals), state_(std::make_unique<Gl>()) {
  options_.Validate();
  gl_.MakeCurrent();
  Gl& s = *state_;

  int tiles = options_.max_tiles;
  cols_ = std::max(1, std::min({tiles, kMaxFramebuffer / options_.width,
                                int(std::ceil(std::sqrt(double(tiles))))}));
  rows_ = std::max(1, std::min((tiles + cols_ - 1) / cols_, kMaxFramebuffer / options_.height));

  s.model.reset(mj_copyModel(nullptr, model));
  mjModel* m = s.model.get();
  m->vis.global.offwidth = cols_ * options_.width;
  m->vis.global.offheight = rows_ * options_.height;
  m->vis.quality.offsamples = 0;  // multisampling would blend segmentation colours
  // MuJoCo allocates a shadow map (4096^2 by default) even when shadows are off.
  if (!options_.shadows) m->vis.quality.shadowsize = 0;
  if (options_.box_quads > 0) m->vis.quality.numquads = options_.box_quads;
  faces_ = m->nmeshface;
  if (options_.lod_pixels > 0) {
    faces_ = SimplifyMeshesForRendering(
        m, PixelErrorAt(options_.lod_pixels, 0.5, options_.fov_deg, options_.width));
  }
  s.data = scenes::MakeData(m);
  near_ = m->vis.map.znear * m->stat.extent;
  far_ = m->vis.map.zfar * m->stat.extent;

  mjv_defaultOption(&s.option);
  // Every geom group: ceilings are in group 3, which MuJoCo's simulate hides by default.
  for (int g = 0; g < mjNGROUP; ++g) s.option.geomgroup[g] = 1;
  mjv_defaultScene(&s.scene);
  mjv_makeScene(m, &s.scene, m->ngeom + 16);
  mjr_defaultContext(&s.context);
  mjr_makeContext(m, &s.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &s.context);
  MJNAV_CHECK(s.context.offWidth >= m->vis.global.offwidth &&
                  s.context.offHeight >= m->vis.global.offheight,
              "OSMesa: off-screen framebuffer of " << m->vis.global.offwidth << "x"
                                                   << m->vis.global.offheight
                                                   << " could not be created");

  // The scene is static: build its geoms once; each view only moves the camera.
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  mjv_updateScene(m, s.data.get(), &s.option, nullptr, &camera, mjCAT_ALL, &s.scene);
  s.scene.flags[mjRND_SHADOW] = options_.shadows;
  s.scene.flags[mjRND_REFLECTION] = options_.reflections;
  s.scene.flags[mjRND_SKYBOX] = 0;
  s.geoms.assign(s.scene.geoms, s.scene.geoms + s.scene.ngeom);
  s.first_light = m->vis.headlight.active ? 1 : 0;
  s.lights.assign(s.scene.lights + std::min(s.first_light, s.scene.nlight),
                  s.scene.lights + s.scene.nlight);
  for (int k = 0; k < int(s.geoms.size()); ++k) {
    mjvGeom& g = s.geoms[k];
    g.segid = k;
    int32_t label = dataset::kLabelStructure;
    bool cullable = false;
    Bounds3 bounds;
    if (g.objtype == mjOBJ_GEOM) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g.objid);
      int object = name ? scenes::ObjectIdOfGeom(name) : -1;
      if (object >= 0) label = object;
      cullable = m->geom_type[g.objid] != mjGEOM_PLANE;
      if (cullable) bounds = GeomBounds(m, s.data.get(), g.objid);
    }
    s.label_of_segid.push_back(label);
    s.cullable.push_back(cullable);
    s.bounds.push_back(bounds);
  }

  double half_x = options_.fov_deg * kPi / 360.0;
  s.tan_half_x = std::tan(half_x);
  s.tan_half_y = s.tan_half_x * options_.height / options_.width;
  s.rgb.resize(size_t(3) * m->vis.global.offwidth * m->vis.global.offheight);
  s.depth.resize(size_t(m->vis.global.offwidth) * m->vis.global.offheight);
}

ViewRenderer::~ViewRenderer() { gl_.MakeCurrent(); }

void ViewRenderer::Render(const std::vector<CameraPose>& poses, dataset::Views& out,
                          int offset) {
  MJNAV_CHECK(out.width == options_.width && out.height == options_.height &&
                  offset >= 0 && offset + int(poses.size()) <= out.count,
              "ViewRenderer::Render: output views do not match the renderer's size or count");
  gl_.MakeCurrent();
  // Several renderers may share one GL context: bind this one's framebuffer.
  mjr_setBuffer(mjFB_OFFSCREEN, &state_->context);
  for (int begin = 0; begin < int(poses.size()); begin += tiles()) {
    int count = std::min(tiles(), int(poses.size()) - begin);
    RenderTiles(poses.data() + begin, count, out, offset + begin);
  }
}

void ViewRenderer::SetCamera(const CameraPose& pose, const std::vector<uint8_t>* seen) {
  Gl& s = *state_;
  double a = pose.azimuth_deg * kPi / 180.0;
  Eigen::Vector3d forward(std::cos(a), std::sin(a), 0);
  Eigen::Vector3d right(std::sin(a), -std::cos(a), 0);
  Eigen::Vector3d up(0, 0, 1);
  for (mjvGLCamera& cam : s.scene.camera) {
    for (int i = 0; i < 3; ++i) {
      cam.pos[i] = float(pose.position[i]);
      cam.forward[i] = float(forward[i]);
      cam.up[i] = float(up[i]);
    }
    cam.frustum_near = float(near_);
    cam.frustum_far = float(far_);
    cam.frustum_center = 0;
    cam.frustum_top = float(near_ * s.tan_half_y);
    cam.frustum_bottom = -cam.frustum_top;
  }
  if (s.model->vis.headlight.active && s.scene.nlight > 0) {
    for (int i = 0; i < 3; ++i) {
      s.scene.lights[0].pos[i] = float(pose.position[i]);
      s.scene.lights[0].dir[i] = float(forward[i]);
    }
  }

  // Realistic houses have a lamp per room: light each view with the nearest ones.
  if (int(s.lights.size()) > kLampsPerView) {
    auto distance = [&](const mjvLight& l) {
      return (Eigen::Vector3d(l.pos[0], l.pos[1], l.pos[2]) - pose.position).squaredNorm();
    };
    std::vector<mjvLight> nearest = s.lights;
    std::partial_sort(nearest.begin(), nearest.begin() + kLampsPerView, nearest.end(),
                      [&](const mjvLight& a, const mjvLight& b) { return distance(a) < distance(b); });
    std::copy_n(nearest.begin(), kLampsPerView, s.scene.lights + s.first_light);
    s.scene.nlight = s.first_light + kLampsPerView;
  }

  // Culling: keep a geom unless its bounding sphere lies wholly outside one of the four side
  // planes of the frustum (inward normals tan*forward -+ right, tan*forward -+ up), or the
  // room portals say walls hide it, or (colour pass) segmentation saw none of it.
  s.scene.ngeom = 0;
  Eigen::Vector3d normals[4] = {s.tan_half_x * forward - right, s.tan_half_x * forward + right,
                                s.tan_half_y * forward - up, s.tan_half_y * forward + up};
  for (auto& n : normals) n.normalize();
  const bool use_portals = options_.cull && portals_ && !portals_->empty() && !seen;
  RoomPortals::View portal_view;
  if (use_portals) portal_view = portals_->From(pose.position);
  for (const mjvGeom& g : s.geoms) {
    const int id = g.segid;
    if (seen && !(*seen)[id]) continue;
    if (options_.cull && s.cullable[id]) {
      const Bounds3& b = s.bounds[id];
      const double radius = b.radius();
      const Eigen::Vector3d c = b.centre() - pose.position;
      bool outside = c.dot(forward) < -radius;
      for (const auto& n : normals) outside = outside || c.dot(n) < -radius;
      if (outside) continue;
      if (use_portals && !portal_view.MaySee(b)) continue;
    }
    s.scene.geoms[s.scene.ngeom++] = g;
  }
}

void ViewRenderer::RenderTiles(const CameraPose* poses, int count, dataset::Views& out,
                               int offset) {
  Gl& s = *state_;
  const int w = options_.width, h = options_.height;
  const int buffer_w = s.model->vis.global.offwidth;
  const int used_rows = (count + cols_ - 1) / cols_;
  mjrRect read_rect{0, 0, buffer_w, used_rows * h};
  auto tile_rect = [&](int t) { return mjrRect{(t % cols_) * w, (t / cols_) * h, w, h}; };
  // Index in the read-back of image pixel (x, y) of tile t, y = 0 the top row.
  auto buffer_index = [&](int t, int x, int y) {
    return size_t((t / cols_) * h + (h - 1 - y)) * buffer_w + (t % cols_) * w + x;
  };

  const dataset::Modalities& mod = options_.modalities;
  // Segmentation first: it tells which geoms each view sees, so the colour pass (when culling)
  // draws only those; the depth test picks the same surfaces either way.
  const int num_segids = int(s.label_of_segid.size());
  s.seen.resize(count);
  if (mod.semantic) {
    s.scene.flags[mjRND_SEGMENT] = 1;
    s.scene.flags[mjRND_IDCOLOR] = 1;
    for (int t = 0; t < count; ++t) {
      SetCamera(poses[t], nullptr);
      mjr_render(tile_rect(t), &s.scene, &s.context);
    }
    mjr_readPixels(s.rgb.data(), nullptr, read_rect, &s.context);
    s.scene.flags[mjRND_SEGMENT] = 0;
    s.scene.flags[mjRND_IDCOLOR] = 0;
    for (int t = 0; t < count; ++t) {
      s.seen[t].assign(num_segids, 0);
      size_t view = size_t(offset + t) * w * h;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const unsigned char* p = &s.rgb[3 * buffer_index(t, x, y)];
          int code = p[0] | (p[1] << 8) | (p[2] << 16);
          int32_t label = dataset::kLabelNothing;
          if (code > 0 && code <= num_segids) {
            label = s.label_of_segid[code - 1];
            s.seen[t][code - 1] = 1;
          }
          out.semantic[view + size_t(y) * w + x] = label;
        }
      }
    }
  }
  if (mod.rgb || mod.depth) {
    for (int t = 0; t < count; ++t) {
      SetCamera(poses[t], mod.semantic && options_.cull ? &s.seen[t] : nullptr);
      mjr_render(tile_rect(t), &s.scene, &s.context);
    }
    mjr_readPixels(mod.rgb ? s.rgb.data() : nullptr, mod.depth ? s.depth.data() : nullptr,
                   read_rect, &s.context);
    for (int t = 0; t < count; ++t) {
      size_t view = size_t(offset + t) * w * h;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          size_t src = buffer_index(t, x, y);
          size_t dst = view + size_t(y) * w + x;
          if (mod.rgb) std::copy_n(&s.rgb[3 * src], 3, &out.rgb[3 * dst]);
          if (mod.depth) {
            float d = s.depth[src];
            out.depth[dst] =
                d >= 1.0f ? 0.0f : float(near_ / (1.0 - d * (1.0 - near_ / far_)));
          }
        }
      }
    }
  }
}

}  // namespace mjnav::renderer
