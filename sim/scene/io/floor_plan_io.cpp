#include "sim/scene/io/floor_plan_io.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/config_node.h"
#include "sim/core/error.h"
#include "sim/scene/model/polygon2d.h"

namespace millimap {
namespace {

// ---- Parsing ---------------------------------------------------------------------------------

OpeningKind ParseOpeningKind(const ConfigNode& node) {
  const std::string s = node.As<std::string>();
  for (OpeningKind k : {OpeningKind::kDoor, OpeningKind::kGlass, OpeningKind::kLift,
                        OpeningKind::kWindow}) {
    if (s == ToString(k)) return k;
  }
  node.Fail("expected one of door, glass, lift, window, got '" + s + "'");
}

ObjectKind ParseObjectKind(const ConfigNode& node) {
  const std::string s = node.As<std::string>();
  for (ObjectKind k : {ObjectKind::kPillar, ObjectKind::kHandrail, ObjectKind::kBox}) {
    if (s == ToString(k)) return k;
  }
  node.Fail("expected one of pillar, handrail, box, got '" + s + "'");
}

std::vector<Eigen::Vector2d> ParsePoints(const ConfigNode& node) {
  node.RequireSequence();
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 0; i < node.size(); ++i) {
    const ConfigNode p = node.At(i);
    const std::vector<double> xy = p.As<std::vector<double>>();
    if (xy.size() != 2)
      p.Fail("expected a point [x, y], got " + std::to_string(xy.size()) + " numbers");
    points.emplace_back(xy[0], xy[1]);
  }
  return points;
}

// Each element list: parse every element with `parse`, naming the element in errors.
template <typename T, typename Parse>
std::vector<T> ParseList(const ConfigNode& root, const char* key, std::vector<int>* lines,
                         Parse parse) {
  std::vector<T> out;
  if (!root.Has(key)) return out;
  const ConfigNode list = root[key];
  list.RequireSequence();
  for (size_t i = 0; i < list.size(); ++i) {
    const ConfigNode e = list.At(i);
    e.RequireMap();
    const std::string id = e.Require<std::string>("id");
    try {
      out.push_back(parse(e, id));
    } catch (const InputError& error) {
      // Name the element as well as the key: "...: key 'walls[2].height': ... (wall 'w3')".
      throw InputError(std::string(error.what()) + " (element '" + id + "')");
    }
    if (lines != nullptr) lines->push_back(e.line());
  }
  return out;
}

// ---- Writing ---------------------------------------------------------------------------------

std::string Num(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

// A YAML scalar for a string: plain when that reads back as the same string, else quoted.
std::string Str(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                      c == '.' || c == '/');
  if (plain) {
    // Words YAML would read as something else (numbers, booleans, null).
    static const std::set<std::string> special = {"true", "false", "yes", "no", "on", "off",
                                                  "null", "y", "n", "True", "False", "Null", "~"};
    plain = !special.count(s) &&
            !(std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '.');
  }
  if (plain) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string Points(const std::vector<Eigen::Vector2d>& points) {
  std::string s = "[";
  for (size_t i = 0; i < points.size(); ++i) {
    s += (i ? ", [" : "[") + Num(points[i].x()) + ", " + Num(points[i].y()) + "]";
  }
  return s + "]";
}

// ---- Validation ------------------------------------------------------------------------------

class Checker {
 public:
  Checker(const std::string& file, const FloorPlanLines* lines) : file_(file), lines_(lines) {}

  void Element(const char* kind, const std::string& id, const std::vector<int>* lines, size_t i) {
    where_ = file_;
    const int line = lines != nullptr && i < lines->size() ? (*lines)[i] : 0;
    if (line > 0) where_ += ":" + std::to_string(line);
    where_ += std::string(": ") + kind + " '" + id + "'";
  }
  void Plan() {
    where_ = file_;
    if (lines_ != nullptr && lines_->plan > 0) where_ += ":" + std::to_string(lines_->plan);
    where_ += ": plan";
  }
  void Require(bool ok, const std::string& what) const { RequireInput(ok, where_, what); }
  void Positive(double v, const char* name) const {
    Require(std::isfinite(v) && v > 0, std::string(name) + " must be > 0, got " + Num(v));
  }
  void NonNegative(double v, const char* name) const {
    Require(std::isfinite(v) && v >= 0, std::string(name) + " must be >= 0, got " + Num(v));
  }
  void Construction(const ConstructionLibrary& library, const std::string& name) const {
    library.Require(name, where_);
  }
  void Points(const std::vector<Eigen::Vector2d>& points) const {
    for (size_t i = 0; i < points.size(); ++i) {
      Require(points[i].allFinite(), "vertex " + std::to_string(i) + " is not finite");
    }
  }
  const FloorPlanLines* lines() const { return lines_; }

 private:
  std::string file_;
  const FloorPlanLines* lines_;
  std::string where_;
};

std::string PointText(const Eigen::Vector2d& p) {
  return "(" + Num(p.x()) + ", " + Num(p.y()) + ")";
}

void CheckPolyline(const Checker& c, const std::vector<Eigen::Vector2d>& points, bool closed) {
  c.Points(points);
  const int n = static_cast<int>(points.size());
  const int segments = closed ? n : n - 1;
  for (int i = 0; i < segments; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % n];
    c.Require((b - a).norm() > 1e-6, "segment " + std::to_string(i) + " from " + PointText(a) +
                                         " to " + PointText(b) + " has zero length");
  }
  const std::array<int, 2> cross = FindSelfIntersection(points, closed);
  c.Require(cross[0] < 0, "polyline intersects itself: segment " + std::to_string(cross[0]) +
                              " meets segment " + std::to_string(cross[1]));
}

}  // namespace

int NumSegments(const Wall& wall) {
  const int n = static_cast<int>(wall.polyline.size());
  return wall.closed ? n : std::max(0, n - 1);
}

OpeningSpan LocateOpening(const Wall& wall, const Opening& opening) {
  const int n = static_cast<int>(wall.polyline.size());
  double along = 0;
  for (int i = 0; i < NumSegments(wall); ++i) {
    const double length = (wall.polyline[(i + 1) % n] - wall.polyline[i]).norm();
    if (opening.position >= along && opening.position <= along + length) {
      const double centre = opening.position - along;
      return {i, centre - opening.width / 2, centre + opening.width / 2};
    }
    along += length;
  }
  return {};
}

double JointSetback(const Wall& wall, int segment, bool at_end) {
  const int n = static_cast<int>(wall.polyline.size());
  const int segments = NumSegments(wall);
  // The joint vertex and the neighbouring segment's far vertex.
  int prev, joint, next;
  if (at_end) {
    if (!wall.closed && segment == segments - 1) return 0;
    prev = segment;
    joint = (segment + 1) % n;
    next = (segment + 2) % n;
  } else {
    if (!wall.closed && segment == 0) return 0;
    prev = (segment + n - 1) % n;
    joint = segment;
    next = (segment + 1) % n;
  }
  const Eigen::Vector2d u = (wall.polyline[joint] - wall.polyline[prev]).normalized();
  const Eigen::Vector2d v = (wall.polyline[next] - wall.polyline[joint]).normalized();
  // Turn angle theta between the directions; the mitre plane bisects the corner, and sits
  // (t/2) tan(theta/2) from the joint along each face. tan(theta/2) = |u x v| / (1 + u.v).
  const double tan_half = std::abs(u.x() * v.y() - u.y() * v.x()) / (1 + u.dot(v));
  if (!(tan_half <= kMaxMitreTan)) return 0;  // too sharp: square ends instead (see extrude)
  return wall.thickness / 2 * tan_half;
}

FloorPlan ParseFloorPlan(const std::string& yaml_text, const std::string& name,
                         FloorPlanLines* lines) {
  const ConfigNode root = ConfigNode::FromString(yaml_text, name);
  root.RequireMap();
  root.RejectUnknownKeys({"name", "level", "ceiling_height", "constructions", "floor_construction",
                          "ceiling_construction", "walls", "openings", "objects"});
  FloorPlanLines local;
  FloorPlanLines* l = lines != nullptr ? lines : &local;
  *l = FloorPlanLines{};
  l->plan = root.line();
  FloorPlan plan;
  plan.name = root.Require<std::string>("name");
  plan.level = root.Get("level", plan.level);
  plan.ceiling_height = root.Get("ceiling_height", plan.ceiling_height);
  plan.constructions = root.Get("constructions", plan.constructions);
  plan.floor_construction = root.Get("floor_construction", plan.floor_construction);
  plan.ceiling_construction = root.Get("ceiling_construction", plan.ceiling_construction);
  plan.walls =
      ParseList<Wall>(root, "walls", &l->walls, [](const ConfigNode& e, const std::string& id) {
        e.RejectUnknownKeys({"id", "polyline", "closed", "thickness", "height", "construction"});
        Wall w;
        w.id = id;
        e.RequireKey("polyline");
        w.polyline = ParsePoints(e["polyline"]);
        if (w.polyline.size() < 2) e["polyline"].Fail("expected at least two vertices");
        w.closed = e.Get("closed", w.closed);
        w.thickness = e.Get("thickness", w.thickness);
        w.height = e.Get("height", w.height);
        w.construction = e.Get("construction", w.construction);
        return w;
      });
  const auto opening = [](const ConfigNode& e, const std::string& id) {
    e.RejectUnknownKeys({"id", "kind", "wall", "position", "width", "sill", "height",
                         "panel_thickness", "construction", "open"});
    Opening o;
    o.id = id;
    if (e.Has("kind")) o.kind = ParseOpeningKind(e["kind"]);
    o.wall = e.Require<std::string>("wall");
    o.position = e.Require<double>("position");
    o.width = e.Get("width", o.width);
    o.sill = e.Get("sill", o.sill);
    o.height = e.Get("height", o.height);
    o.panel_thickness = e.Get("panel_thickness", o.panel_thickness);
    o.construction = e.Get("construction", o.construction);
    o.open = e.Get("open", o.open);
    return o;
  };
  plan.openings = ParseList<Opening>(root, "openings", &l->openings, opening);
  plan.objects = ParseList<FloorObject>(
      root, "objects", &l->objects, [](const ConfigNode& e, const std::string& id) {
        e.RejectUnknownKeys({"id", "kind", "footprint", "base", "height", "construction"});
        FloorObject o;
        o.id = id;
        if (e.Has("kind")) o.kind = ParseObjectKind(e["kind"]);
        e.RequireKey("footprint");
        o.footprint = ParsePoints(e["footprint"]);
        if (o.footprint.size() < 3) e["footprint"].Fail("expected at least three vertices");
        o.base = e.Get("base", o.base);
        o.height = e.Get("height", o.height);
        o.construction = e.Get("construction", o.construction);
        return o;
      });
  return plan;
}

FloorPlan LoadFloorPlan(const std::string& path, FloorPlanLines* lines) {
  std::ifstream in(path);
  if (!in) ThrowInputError(path, "cannot open floor plan");
  std::stringstream text;
  text << in.rdbuf();
  return ParseFloorPlan(text.str(), path, lines);
}

std::string FloorPlanToYaml(const FloorPlan& plan) {
  std::ostringstream s;
  s << "# millimap floor plan (schema: scenes/README.md). "
       "Metres, REP-103 frame, z = 0 is the floor.\n";
  s << "name: " << Str(plan.name) << "\n";
  s << "level: " << plan.level << "\n";
  s << "ceiling_height: " << Num(plan.ceiling_height) << "\n";
  if (!plan.constructions.empty()) s << "constructions: " << Str(plan.constructions) << "\n";
  s << "floor_construction: " << Str(plan.floor_construction) << "\n";
  s << "ceiling_construction: " << Str(plan.ceiling_construction) << "\n";
  s << "walls:" << (plan.walls.empty() ? " []" : "") << "\n";
  for (const Wall& w : plan.walls) {
    s << "  - id: " << Str(w.id) << "\n";
    s << "    polyline: " << Points(w.polyline) << "\n";
    s << "    closed: " << (w.closed ? "true" : "false") << "\n";
    s << "    thickness: " << Num(w.thickness) << "\n";
    s << "    height: " << Num(w.height) << "\n";
    s << "    construction: " << Str(w.construction) << "\n";
  }
  s << "openings:" << (plan.openings.empty() ? " []" : "") << "\n";
  for (const Opening& o : plan.openings) {
    s << "  - id: " << Str(o.id) << "\n";
    s << "    kind: " << ToString(o.kind) << "\n";
    s << "    wall: " << Str(o.wall) << "\n";
    s << "    position: " << Num(o.position) << "\n";
    s << "    width: " << Num(o.width) << "\n";
    s << "    sill: " << Num(o.sill) << "\n";
    s << "    height: " << Num(o.height) << "\n";
    s << "    panel_thickness: " << Num(o.panel_thickness) << "\n";
    s << "    construction: " << Str(o.construction) << "\n";
    s << "    open: " << (o.open ? "true" : "false") << "\n";
  }
  s << "objects:" << (plan.objects.empty() ? " []" : "") << "\n";
  for (const FloorObject& o : plan.objects) {
    s << "  - id: " << Str(o.id) << "\n";
    s << "    kind: " << ToString(o.kind) << "\n";
    s << "    footprint: " << Points(o.footprint) << "\n";
    s << "    base: " << Num(o.base) << "\n";
    s << "    height: " << Num(o.height) << "\n";
    s << "    construction: " << Str(o.construction) << "\n";
  }
  return s.str();
}

void SaveFloorPlan(const std::string& path, const FloorPlan& plan) {
  WriteFileAtomic(path, FloorPlanToYaml(plan));
}

void ValidateFloorPlan(const FloorPlan& plan, const ConstructionLibrary& library,
                       const std::string& file, const FloorPlanLines* lines) {
  Checker c(file, lines);
  c.Plan();
  c.Positive(plan.ceiling_height, "ceiling_height");
  c.Construction(library, plan.floor_construction);
  c.Construction(library, plan.ceiling_construction);

  // Ids name mesh elements, so they are unique across walls, openings and objects; "floor" and
  // "ceiling" are the slabs'.
  std::set<std::string> ids = {"floor", "ceiling"};
  auto unique_id = [&](const std::string& id) {
    c.Require(!id.empty(), "id is empty");
    c.Require(ids.insert(id).second, "duplicate id (ids must be unique across walls, openings and "
                                     "objects; 'floor' and 'ceiling' are reserved)");
  };
  std::map<std::string, const Wall*> walls;
  for (size_t i = 0; i < plan.walls.size(); ++i) {
    const Wall& w = plan.walls[i];
    c.Element("wall", w.id, lines ? &lines->walls : nullptr, i);
    unique_id(w.id);
    c.Construction(library, w.construction);
    c.Positive(w.thickness, "thickness");
    c.Positive(w.height, "height");
    c.Require(w.polyline.size() >= (w.closed ? 3u : 2u),
              w.closed ? "a closed wall needs at least three vertices"
                       : "needs at least two vertices");
    CheckPolyline(c, w.polyline, w.closed);
    walls[w.id] = &w;
  }
  std::map<std::string, std::vector<std::pair<OpeningSpan, std::string>>> spans_by_wall;
  for (size_t i = 0; i < plan.openings.size(); ++i) {
    const Opening& o = plan.openings[i];
    c.Element("opening", o.id, lines ? &lines->openings : nullptr, i);
    unique_id(o.id);
    c.Construction(library, o.construction);
    c.Positive(o.width, "width");
    c.Positive(o.height, "height");
    c.Positive(o.panel_thickness, "panel_thickness");
    c.NonNegative(o.sill, "sill");
    c.NonNegative(o.position, "position");
    const auto it = walls.find(o.wall);
    c.Require(it != walls.end(), "refers to unknown wall '" + o.wall + "'");
    const Wall& w = *it->second;
    c.Require(o.sill + o.height <= w.height + 1e-9,
              "sill + height " + Num(o.sill + o.height) + " m exceeds the wall's height " +
                  Num(w.height) + " m");
    c.Require(o.panel_thickness <= w.thickness + 1e-9,
              "panel_thickness " + Num(o.panel_thickness) + " m exceeds the wall's thickness " +
                  Num(w.thickness) + " m");
    const OpeningSpan span = LocateOpening(w, o);
    c.Require(span.segment >= 0,
              "position " + Num(o.position) + " m lies beyond the end of wall '" + w.id + "'");
    const int n = static_cast<int>(w.polyline.size());
    const double length = (w.polyline[(span.segment + 1) % n] - w.polyline[span.segment]).norm();
    const double lo = JointSetback(w, span.segment, false);
    const double hi = length - JointSetback(w, span.segment, true);
    c.Require(o.width <= hi - lo + 1e-9,
              "width " + Num(o.width) + " m is wider than its wall segment " +
                  std::to_string(span.segment) + " (" + Num(hi - lo) + " m clear of the corners)");
    c.Require(span.start >= lo - 1e-9 && span.end <= hi + 1e-9,
              "extends outside wall segment " + std::to_string(span.segment) + " of '" + w.id +
                  "' (it spans " + Num(span.start) + " to " + Num(span.end) +
                  " m along the segment; clear of the corners is " + Num(lo) + " to " + Num(hi) +
                  " m)");
    for (const auto& [other, other_id] : spans_by_wall[o.wall]) {
      c.Require(other.segment != span.segment || span.end <= other.start + 1e-9 ||
                    other.end <= span.start + 1e-9,
                "overlaps opening '" + other_id + "' in wall '" + w.id + "'");
    }
    spans_by_wall[o.wall].push_back({span, o.id});
  }
  for (size_t i = 0; i < plan.objects.size(); ++i) {
    const FloorObject& o = plan.objects[i];
    c.Element("object", o.id, lines ? &lines->objects : nullptr, i);
    unique_id(o.id);
    c.Construction(library, o.construction);
    c.Positive(o.height, "height");
    c.Require(std::isfinite(o.base), "base is not finite");
    c.Require(o.footprint.size() >= 3, "footprint needs at least three vertices, got " +
                                           std::to_string(o.footprint.size()));
    c.Points(o.footprint);
    c.Require(std::abs(SignedArea(o.footprint)) > 1e-9, "footprint has no area");
    CheckPolyline(c, o.footprint, true);
  }
}

FloorPlan LoadValidFloorPlan(const std::string& path, const ConstructionLibrary& library) {
  FloorPlanLines lines;
  FloorPlan plan = LoadFloorPlan(path, &lines);
  ValidateFloorPlan(plan, library, path, &lines);
  return plan;
}

}  // namespace millimap
