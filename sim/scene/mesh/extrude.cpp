#include "sim/scene/mesh/extrude.h"

#include <algorithm>
#include <limits>
#include <string>

#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/model/polygon2d.h"

namespace millimap {
namespace {

constexpr double kEps = 1e-9;

Eigen::Vector2d LeftNormal(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

TriangleTag TagFor(const std::string& construction, const std::string& element,
                   const ConstructionLibrary& library, TriangleMesh* mesh) {
  TriangleTag tag;
  tag.semantic_class = library.Require(construction, "element '" + element + "'").semantic_class;
  tag.construction = mesh->ConstructionIndex(construction);
  tag.element = mesh->AddElement(element);
  return tag;
}

// The left and right face corners of a wall segment at one of its ends: on the mitre line at a
// joint, square at a free end or a joint too sharp to mitre (JointSetback returns 0 there).
struct EndCorners {
  Eigen::Vector2d left, right;
};

EndCorners SegmentEnd(const Wall& wall, int segment, bool at_end) {
  const int n = static_cast<int>(wall.polyline.size());
  const Eigen::Vector2d a = wall.polyline[segment];
  const Eigen::Vector2d b = wall.polyline[(segment + 1) % n];
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d p = at_end ? b : a;
  const double h = wall.thickness / 2;
  const bool free_end = at_end ? (!wall.closed && segment == NumSegments(wall) - 1)
                               : (!wall.closed && segment == 0);
  if (free_end || JointSetback(wall, segment, at_end) == 0) {
    return {p + h * LeftNormal(d), p - h * LeftNormal(d)};
  }
  // The neighbouring segment's direction.
  const Eigen::Vector2d other =
      at_end ? (wall.polyline[(segment + 2) % n] - b).normalized()
             : (a - wall.polyline[(segment + n - 1) % n]).normalized();
  const Eigen::Vector2d u = at_end ? d : other, v = at_end ? other : d;
  // Offset lines at +-h from both centre lines meet at p +- h (n_u + n_v) / (1 + u.v).
  const Eigen::Vector2d m = h * (LeftNormal(u) + LeftNormal(v)) / (1 + u.dot(v));
  return {p + m, p - m};
}

void ExtrudeWall(const Wall& wall, const std::vector<const Opening*>& openings,
                 const ConstructionLibrary& library, TriangleMesh* mesh) {
  const TriangleTag tag = TagFor(wall.construction, wall.id, library, mesh);
  const int n = static_cast<int>(wall.polyline.size());
  const double h = wall.thickness / 2;
  for (int segment = 0; segment < NumSegments(wall); ++segment) {
    const Eigen::Vector2d a = wall.polyline[segment];
    const Eigen::Vector2d d = (wall.polyline[(segment + 1) % n] - a).normalized();
    const double length = (wall.polyline[(segment + 1) % n] - a).norm();
    const Eigen::Vector2d nl = LeftNormal(d);
    // Openings in this segment, by start.
    std::vector<std::pair<OpeningSpan, const Opening*>> spans;
    for (const Opening* o : openings) {
      const OpeningSpan span = LocateOpening(wall, *o);
      if (span.segment == segment) spans.push_back({span, o});
    }
    std::sort(spans.begin(), spans.end(),
              [](const auto& x, const auto& y) { return x.first.start < y.first.start; });
    auto cut = [&](double s, double half) -> EndCorners {
      return {a + s * d + half * nl, a + s * d - half * nl};
    };
    // A box-like piece between two cross-sections; footprint counter-clockwise.
    auto piece = [&](const EndCorners& from, const EndCorners& to, double z0, double z1,
                     const TriangleTag& t, double thickness) {
      if (z1 - z0 <= kEps) return;
      AddPrism({from.right, to.right, to.left, from.left}, z0, z1, t, mesh,
               {PrismSlabFaces::Kind::kSideEdges02, static_cast<float>(thickness)});
    };
    const EndCorners start = SegmentEnd(wall, segment, false);
    const EndCorners end = SegmentEnd(wall, segment, true);
    double s = 0;
    EndCorners from = start;
    for (const auto& [span, o] : spans) {
      if (span.start > s + kEps)
        piece(from, cut(span.start, h), 0, wall.height, tag, wall.thickness);
      const EndCorners lo = cut(span.start, h), hi = cut(span.end, h);
      piece(lo, hi, 0, o->sill, tag, wall.thickness);                        // below a window
      piece(lo, hi, o->sill + o->height, wall.height, tag, wall.thickness);  // lintel
      if (!o->open) {
        const TriangleTag panel = TagFor(o->construction, o->id, library, mesh);
        piece(cut(span.start, o->panel_thickness / 2), cut(span.end, o->panel_thickness / 2),
              o->sill, o->sill + o->height, panel, o->panel_thickness);
      }
      s = span.end;
      from = hi;
    }
    if (length > s + kEps) piece(from, end, 0, wall.height, tag, wall.thickness);
  }
}

void AddSlab(const std::string& construction, const std::string& id, double z0, double z1,
             const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
             const ConstructionLibrary& library, TriangleMesh* mesh) {
  const TriangleTag tag = TagFor(construction, id, library, mesh);
  AddPrism({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, z0, z1, tag, mesh,
           {PrismSlabFaces::Kind::kBottomTop, static_cast<float>(z1 - z0)});
}

}  // namespace

void AddPrism(const std::vector<Eigen::Vector2d>& footprint, double z0, double z1,
              const TriangleTag& tag, TriangleMesh* mesh, const PrismSlabFaces& slab) {
  std::vector<Eigen::Vector2d> ccw = footprint;
  const int n = static_cast<int>(ccw.size());
  // Slab thickness of the side on each edge of the footprint as given; reversed with it.
  std::vector<float> side(n, 0.0f);
  if (slab.kind == PrismSlabFaces::Kind::kSideEdges02 && n == 4) side[0] = side[2] = slab.thickness;
  if (SignedArea(ccw) < 0) {
    std::reverse(ccw.begin(), ccw.end());
    // Edge i (i -> i + 1) of the reversed polygon is edge n - 2 - i of the original.
    std::vector<float> reversed(n);
    for (int i = 0; i < n; ++i) reversed[i] = side[((n - 2 - i) % n + n) % n];
    side = reversed;
  }
  const float caps = slab.kind == PrismSlabFaces::Kind::kBottomTop ? slab.thickness : 0.0f;
  const int base = static_cast<int>(mesh->vertices.size());
  for (const Eigen::Vector2d& p : ccw) mesh->vertices.emplace_back(p.x(), p.y(), z0);
  for (const Eigen::Vector2d& p : ccw) mesh->vertices.emplace_back(p.x(), p.y(), z1);
  auto add = [&](int i, int j, int k, float thickness) {
    mesh->triangles.emplace_back(base + i, base + j, base + k);
    TriangleTag t = tag;
    t.slab_thickness = thickness;
    mesh->tags.push_back(t);
  };
  for (const std::array<int, 3>& t : TriangulatePolygon(ccw)) {
    add(t[0], t[2], t[1], caps);              // bottom faces down: clockwise seen from above
    add(n + t[0], n + t[1], n + t[2], caps);  // top faces up
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // Edge i -> j of a counter-clockwise polygon has the outside on its right.
    add(i, j, n + j, side[i]);
    add(i, n + j, n + i, side[i]);
  }
}

void AddBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const std::string& construction,
            const std::string& element_id, SemanticClass semantic_class, TriangleMesh* mesh) {
  TriangleTag tag;
  tag.construction = mesh->ConstructionIndex(construction);
  tag.element = mesh->AddElement(element_id);
  tag.semantic_class = semantic_class;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const int base = static_cast<int>(mesh->vertices.size());
      // Corners in the (u, v) plane, counter-clockwise about +axis (e_u x e_v = e_axis); the
      // triangles are reversed on the low side so that every face turns outward.
      const float uu[4] = {lo[u], hi[u], hi[u], lo[u]};
      const float vv[4] = {lo[v], lo[v], hi[v], hi[v]};
      for (int c = 0; c < 4; ++c) {
        Eigen::Vector3f p;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = uu[c];
        p[v] = vv[c];
        mesh->vertices.push_back(p);
      }
      if (side) {
        mesh->triangles.emplace_back(base, base + 1, base + 2);
        mesh->triangles.emplace_back(base, base + 2, base + 3);
      } else {
        mesh->triangles.emplace_back(base, base + 2, base + 1);
        mesh->triangles.emplace_back(base, base + 3, base + 2);
      }
      mesh->tags.push_back(tag);
      mesh->tags.push_back(tag);
    }
  }
}

TriangleMesh ExtrudeFloorPlan(const FloorPlan& plan, const ConstructionLibrary& library,
                              const ExtrudeOptions& options) {
  TriangleMesh mesh;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Wall& wall : plan.walls) {
    std::vector<const Opening*> openings;
    for (const Opening& o : plan.openings) {
      if (o.wall == wall.id) openings.push_back(&o);
    }
    const size_t first_vertex = mesh.vertices.size();
    ExtrudeWall(wall, openings, library, &mesh);
    for (size_t v = first_vertex; v < mesh.vertices.size(); ++v) {
      lo = lo.cwiseMin(mesh.vertices[v].head<2>().cast<double>());
      hi = hi.cwiseMax(mesh.vertices[v].head<2>().cast<double>());
    }
  }
  for (const FloorObject& o : plan.objects) {
    AddPrism(o.footprint, o.base, o.base + o.height, TagFor(o.construction, o.id, library, &mesh),
             &mesh);
    for (const Eigen::Vector2d& p : o.footprint) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (!(lo.x() <= hi.x())) return mesh;  // nothing to put slabs under
  lo.array() -= options.slab_margin;
  hi.array() += options.slab_margin;
  auto thickness = [&](const std::string& name) {
    const double t = library.Require(name, "plan '" + plan.name + "'").TotalThickness();
    return t > 0 ? t : options.default_slab_thickness;
  };
  AddSlab(plan.floor_construction, "floor", -thickness(plan.floor_construction), 0, lo, hi, library,
          &mesh);
  AddSlab(plan.ceiling_construction, "ceiling", plan.ceiling_height,
          plan.ceiling_height + thickness(plan.ceiling_construction), lo, hi, library, &mesh);
  return mesh;
}

}  // namespace millimap
