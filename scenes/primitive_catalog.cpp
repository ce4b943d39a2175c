// Built-in furniture made of boxes: a catalog that needs no files, for tests and quick runs.

#include "core/error.h"
#include "scenes/catalog.h"

namespace mjnav::scenes {
namespace {

// A box in the unit frame of a model: x, y in [-0.5, 0.5], z in [0, 1]; the front faces +y.
struct UnitBox {
  float x0, y0, z0, x1, y1, z1;
  Rgba color;
};

struct Primitive {
  const char* id;
  const char* category;
  double w, d, h;
  std::vector<UnitBox> boxes;
};

constexpr Rgba kWood = {0.55f, 0.36f, 0.2f, 1.f};
constexpr Rgba kDark = {0.12f, 0.12f, 0.14f, 1.f};
constexpr Rgba kWhite = {0.92f, 0.92f, 0.9f, 1.f};
constexpr Rgba kSteel = {0.6f, 0.62f, 0.65f, 1.f};
constexpr Rgba kFabric = {0.3f, 0.4f, 0.6f, 1.f};
constexpr Rgba kGreen = {0.2f, 0.55f, 0.25f, 1.f};

std::vector<UnitBox> Legs(float z1, Rgba c) {
  const float a = 0.42f, b = 0.5f;
  return {{-b, -b, 0, -a, -a, z1, c}, {a, -b, 0, b, -a, z1, c},
          {-b, a, 0, -a, b, z1, c},   {a, a, 0, b, b, z1, c}};
}

std::vector<UnitBox> With(std::vector<UnitBox> a, const std::vector<UnitBox>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<Primitive>& Primitives() {
  static const std::vector<Primitive> kAll = {
      {"table", "Table", 1.2, 0.8, 0.75, With({{-.5f, -.5f, .92f, .5f, .5f, 1, kWood}}, Legs(.92f, kWood))},
      {"door", "Exit", 0.9, 0.06, 2.1, {{-.5f, -.5f, 0, .5f, .5f, 1, kWood}, {.3f, .5f, .45f, .4f, .9f, .5f, kSteel}}},
      {"couch", "Couch", 2.0, 0.9, 0.85,
       {{-.5f, -.5f, 0, .5f, .5f, .5f, kFabric}, {-.5f, -.5f, .5f, .5f, -.2f, 1, kFabric},
        {-.5f, -.2f, .5f, -.42f, .5f, .75f, kFabric}, {.42f, -.2f, .5f, .5f, .5f, .75f, kFabric}}},
      {"fridge", "Refrigerator", 0.7, 0.7, 1.8,
       {{-.5f, -.5f, 0, .5f, .5f, 1, kWhite}, {.3f, .5f, .5f, .38f, .56f, .8f, kSteel}}},
      {"sink", "Sink", 0.6, 0.5, 0.9,
       {{-.5f, -.5f, 0, .5f, .5f, .9f, kWhite}, {-.3f, -.3f, .9f, .3f, .3f, 1, kSteel}}},
      {"microwave", "Microwave", 0.5, 0.35, 0.3,
       {{-.5f, -.5f, 0, .5f, .5f, 1, kSteel}, {-.4f, .5f, .15f, .2f, .53f, .85f, kDark}}},
      {"tv", "TV", 1.0, 0.25, 0.7,
       {{-.5f, -.1f, .25f, .5f, .1f, 1, kDark}, {-.15f, -.5f, 0, .15f, .5f, .05f, kDark},
        {-.04f, -.1f, .05f, .04f, .1f, .25f, kDark}}},
      {"bed", "Bed", 1.6, 2.0, 0.9,
       {{-.5f, -.5f, 0, .5f, .5f, .35f, kWood}, {-.48f, -.45f, .35f, .48f, .5f, .6f, kWhite},
        {-.5f, -.5f, 0, .5f, -.45f, 1, kWood}}},
      {"chair", "Chair", 0.45, 0.45, 0.9,
       With({{-.5f, -.5f, .48f, .5f, .5f, .53f, kWood}, {-.5f, -.5f, .53f, .5f, -.4f, 1, kWood}}, Legs(.48f, kWood))},
      {"toilet", "Toilet", 0.4, 0.65, 0.8,
       {{-.35f, -.1f, 0, .35f, .5f, .5f, kWhite}, {-.5f, -.5f, .5f, .5f, -.1f, 1, kWhite}}},
      {"bathtub", "Bathtub", 0.75, 1.7, 0.55,
       {{-.5f, -.5f, 0, .5f, .5f, .2f, kWhite}, {-.5f, -.5f, .2f, -.4f, .5f, 1, kWhite},
        {.4f, -.5f, .2f, .5f, .5f, 1, kWhite}, {-.4f, -.5f, .2f, .4f, -.45f, 1, kWhite},
        {-.4f, .45f, .2f, .4f, .5f, 1, kWhite}}},
      {"cabinet", "Cabinet", 1.2, 0.5, 0.8,
       {{-.5f, -.5f, 0, .5f, .5f, 1, kWood}, {-.05f, .5f, .7f, .05f, .55f, .8f, kSteel}}},
      {"stove", "Stove", 0.6, 0.6, 0.9,
       {{-.5f, -.5f, 0, .5f, .5f, .95f, kWhite}, {-.4f, -.4f, .95f, .4f, .4f, 1, kDark}}},
      {"desk", "Desk", 1.2, 0.6, 0.75, With({{-.5f, -.5f, .94f, .5f, .5f, 1, kWood}}, Legs(.94f, kWood))},
      {"plant", "Plant", 0.4, 0.4, 1.0,
       {{-.3f, -.3f, 0, .3f, .3f, .3f, kWood}, {-.5f, -.5f, .3f, .5f, .5f, 1, kGreen}}},
  };
  return kAll;
}

void AddBox(MeshPart& part, const UnitBox& b) {
  const uint32_t base = static_cast<uint32_t>(part.vertices.size());
  for (int k = 0; k < 8; ++k)
    part.vertices.emplace_back(k & 1 ? b.x1 : b.x0, k & 2 ? b.y1 : b.y0, k & 4 ? b.z1 : b.z0);
  // Outward-facing triangles of the 6 faces.
  static constexpr uint32_t kFaces[36] = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                          2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  for (uint32_t i : kFaces) part.indices.push_back(base + i);
}

class PrimitiveCatalog : public Catalog {
 public:
  PrimitiveCatalog() {
    for (const Primitive& p : Primitives()) {
      CatalogEntry e;
      e.id = std::string("primitive#") + p.id;
      e.name = p.id;
      e.category = p.category;
      e.source_category = p.category;
      e.source = "primitives";
      e.model = p.id;
      e.size = Eigen::Vector3d(p.w, p.d, p.h);
      e.door_or_window = std::string(p.category) == "Exit";
      e.y_up = false;
      e.creator = "mjnav";
      e.license = "CC0";
      entries_.push_back(e);
    }
  }
  std::string name() const override { return "primitives"; }
  std::string Fingerprint(const CatalogEntry& entry) const override { return "primitives-v1"; }
  Mesh LoadRaw(const CatalogEntry& entry) const override {
    for (const Primitive& p : Primitives()) {
      if (entry.model != p.id) continue;
      Mesh mesh;
      for (const UnitBox& b : p.boxes) {
        MeshPart* part = nullptr;
        for (MeshPart& existing : mesh.parts)
          if (existing.color == b.color) part = &existing;
        if (!part) {
          mesh.parts.emplace_back();
          part = &mesh.parts.back();
          part->color = b.color;
          part->material = "m" + std::to_string(mesh.parts.size() - 1);
        }
        AddBox(*part, b);
      }
      return mesh;
    }
    MJNAV_FAIL("primitives: no model '" << entry.model << "'");
  }
};

}  // namespace

std::unique_ptr<Catalog> OpenPrimitiveCatalog() { return std::make_unique<PrimitiveCatalog>(); }

}  // namespace mjnav::scenes
