#include "gencase/mainlist.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "gencase/fill.hpp"
#include "gencase/shapes.hpp"

namespace sph::gencase {
namespace {

/// The tokens of `text` between white space and the characters of `separators`.
std::vector<std::string> tokens_of(const std::string& text, const char* separators = "|") {
  std::string t = text;
  for (char& ch : t) {
    if (std::strchr(separators, ch)) ch = ' ';
  }
  std::istringstream in(t);
  std::vector<std::string> out;
  for (std::string s; in >> s;) out.push_back(s);
  return out;
}

/// The `|`-separated lower-case tokens of an element's text.
std::vector<std::string> tokens(const XmlElement* e) {
  std::string text = e && e->GetText() ? e->GetText() : "";
  for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return tokens_of(text);
}

const std::set<std::string>& not_yet_commands() {
  static const std::set<std::string> s = {
      "drawellipsoid",  "drawpyramid",   "drawprism",     "drawline",        "drawtriangle",
      "drawbeach",      "drawextrude",   "drawfileply",   "drawfilevtk",     "drawpoint",
      "drawpoints",     "fillpoint",     "fillvoidpoint", "setboxlimitmode", "rotateline",
      "matrixsave",     "matrixload",    "runlist",       "newvar",          "setdpctes",
      "statesave",      "stateload",     "redraw",        "redrawnear",      "setmknextbound",
      "setmknextfluid", "setmkbackvoid", "setfrdrawmode", "clipbox"};
  return s;
}

class Interpreter {
 public:
  Interpreter(const XmlDoc& doc, const CaseDef& c, NodeGrid& grid)
      : doc_(doc), case_(c), grid_(grid) {}

  MainlistResult run(const XmlElement* mainlist) {
    for (const XmlElement* e : active_children(mainlist)) {
      command(e);
      ++result_.commands;
    }
    return std::move(result_);
  }

 private:
  /// The attributes each command and each child element takes.
  static const std::map<std::string, std::vector<const char*>>& attribute_table() {
    static const std::map<std::string, std::vector<const char*>> t = {
        {"setmkfluid", {"mk"}},
        {"setmkbound", {"mk"}},
        {"setmkvoid", {}},
        {"setdrawmode", {"mode"}},
        {"setshapemode", {}},
        {"move", {"x", "y", "z"}},
        {"scale", {"x", "y", "z"}},
        {"rotate", {"ang", "x", "y", "z"}},
        {"matrixreset", {}},
        {"drawbox", {}},
        {"drawcylinder", {"radius", "mask"}},
        {"drawsphere", {"radius"}},
        {"drawfilestl", {"file", "autofill"}},
        {"fillbox", {"x", "y", "z"}},
        {"shapeout", {"file", "reset"}},
        {"point", {"x", "y", "z"}},
        {"size", {"x", "y", "z"}},
        {"endpoint", {"x", "y", "z"}},
        {"boxfill", {}},
        {"modefill", {}},
        {"layers", {"vdp"}},
        {"drawmove", {"x", "y", "z"}},
        {"drawrotate", {"angx", "angy", "angz"}},
        {"drawscale", {"x", "y", "z"}}};
    return t;
  }

  void check_element_attributes(const XmlElement* e) {
    const auto it = attribute_table().find(e->Name());
    if (it == attribute_table().end()) return;  // reported as an unknown command or child
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "comment" || name == "units_comment") continue;
      bool known = false;
      for (const char* ok : it->second) known = known || name == ok;
      if (!known) {
        std::string list;
        for (const char* ok : it->second) list += (list.empty() ? "" : ", ") + std::string(ok);
        doc_.fail(e, "attribute '" + name + "' of <" + e->Name() + "> is not supported",
                  list.empty()
                      ? "remove it"
                      : "check the spelling; <" + std::string(e->Name()) + "> takes " + list);
      }
    }
    for (const XmlElement* c : active_children(e)) check_element_attributes(c);
  }

  void command(const XmlElement* e) {
    check_element_attributes(e);
    const std::string name = e->Name();
    if (name == "setmkfluid") return set_mk(e, PenKind::kFluid);
    if (name == "setmkbound") return set_mk(e, PenKind::kBound);
    if (name == "setmkvoid") {
      pen_.kind = PenKind::kVoid;
      pen_.code = kEmptyNode;
      return;
    }
    if (name == "setdrawmode") return set_draw_mode(e);
    if (name == "setshapemode") return set_shape_mode(e);
    if (name == "move") return compose(e, Transform::translation(attr_vec3(doc_, e)));
    if (name == "scale") return compose(e, Transform::scaling(attr_vec3(doc_, e)));
    if (name == "rotate") {
      const Vec3 axis = attr_vec3(doc_, e);
      if (norm(axis) == 0)
        doc_.fail(e, "the rotation axis (x, y, z) is zero",
                  "give the axis direction, e.g. x=\"0\" y=\"0\" z=\"1\"");
      return compose(e, Transform::rotation(attr_double(doc_, e, "ang"), axis));
    }
    if (name == "matrixreset") {
      pen_.transform = Transform();
      return;
    }
    if (name == "drawbox") return draw_box_command(e);
    if (name == "drawcylinder") return draw_cylinder_command(e);
    if (name == "drawsphere") return draw_sphere_command(e);
    if (name == "drawfilestl") return draw_stl_command(e);
    if (name == "fillbox") return fill_box_command(e);
    if (name == "shapeout") return shape_out(e);
    if (not_yet_commands().count(name)) {
      doc_.fail(e, "the command <" + name + "> is not supported yet",
                "docs/CASE_XML.md lists the commands gencase runs");
    }
    doc_.fail(e, "<" + name + "> is not a mainlist command that gencase supports",
              "check the spelling; docs/CASE_XML.md lists the commands");
  }

  void set_mk(const XmlElement* e, PenKind kind) {
    const long long mk = attr_int(doc_, e, "mk");
    const int count = kind == PenKind::kFluid ? case_.mkfluid_count : case_.mkbound_count;
    if (mk < 0 || mk >= count) {
      doc_.fail(e, "mk=" + std::to_string(mk) + " is outside 0.." + std::to_string(count - 1),
                std::string("raise <mkconfig ") +
                    (kind == PenKind::kFluid ? "fluidcount" : "boundcount") +
                    "> or use a smaller mk");
    }
    pen_.kind = kind;
    pen_.mk_local = static_cast<int>(mk);
    // DualSPHysics numbering: fluid mk = mkfluid + 1, boundary mk = mkbound + fluidcount + 1.
    pen_.code =
        static_cast<NodeCode>(kind == PenKind::kFluid ? mk + 1 : mk + case_.mkfluid_count + 1);
  }

  void set_draw_mode(const XmlElement* e) {
    const std::string mode = attr_string(doc_, e, "mode");
    if (mode == "full")
      pen_.mode = DrawMode::kFull;
    else if (mode == "solid")
      pen_.mode = DrawMode::kSolid;
    else if (mode == "face")
      pen_.mode = DrawMode::kFace;
    else if (mode == "wire")
      doc_.fail(e, "draw mode \"wire\" is not supported yet", "use full, solid or face");
    else
      doc_.fail(e, "unknown draw mode \"" + mode + "\"", "use full, solid or face");
  }

  void set_shape_mode(const XmlElement* e) {
    shape_ = ShapeMode{};
    shape_.actual = shape_.dp = false;
    shape_.bound = false;
    for (const std::string& t : tokens(e)) {
      if (t == "actual")
        shape_.actual = true;
      else if (t == "dp")
        shape_.dp = true;
      else if (t == "bound")
        shape_.bound = true;
      else if (t == "fluid")
        shape_.fluid = true;
      else if (t == "void")
        shape_.empty = true;
      else if (t == "all")
        shape_.bound = shape_.fluid = shape_.empty = true;
      else if (t == "null")
        shape_.bound = shape_.fluid = shape_.empty = false;
      else
        doc_.fail(e, "unknown shape mode \"" + t + "\"",
                  "use actual, dp, bound, fluid, void, all or null");
    }
    if (!shape_.actual && !shape_.dp) shape_.actual = true;
  }

  void compose(const XmlElement*, const Transform& t) {
    pen_.transform = pen_.transform.then_local(t);
  }

  void require_pen(const XmlElement* e) {
    if (pen_.kind == PenKind::kNone) {
      doc_.fail(e, "nothing selected to draw with",
                "add <setmkfluid mk=\"0\"/> or <setmkbound mk=\"0\"/> before it");
    }
  }

  /// <point>, then <size> or <endpoint>: corner and size.
  std::pair<Vec3, Vec3> box_extent(const XmlElement* e) {
    const Vec3 p = attr_vec3(doc_, required_child(doc_, e, "point"));
    const XmlElement* size = optional_child(doc_, e, "size");
    const XmlElement* end = optional_child(doc_, e, "endpoint");
    if (size && end) doc_.fail(end, "both <size> and <endpoint> are given", "keep one of them");
    if (!size && !end)
      doc_.fail(e, "missing <size> (or <endpoint>)", "add <size x=\"..\" y=\"..\" z=\"..\"/>");
    return {p, size ? attr_vec3(doc_, size) : attr_vec3(doc_, end) - p};
  }

  void only_children(const XmlElement* e, const std::set<std::string>& allowed) {
    for (const XmlElement* c : active_children(e)) {
      if (allowed.count(c->Name()) == 0) {
        const bool later = std::string(c->Name()) == "layers" || std::string(c->Name()) == "depth";
        doc_.fail(c,
                  "<" + std::string(c->Name()) + "> inside <" + e->Name() + "> is " +
                      (later ? "not supported yet" : "not supported"),
                  "remove it, or rename it <_" + std::string(c->Name()) + "> to comment it out");
      }
    }
  }

  void check_transform_for_curved(const XmlElement* e) {
    if (pen_.transform.uniform_scale() <= 0) {
      doc_.fail(e, "a non-uniform <scale> before a curved shape is not supported yet",
                "scale x, y and z by the same factor, or draw the shape at its final size");
    }
  }

  void finish_draw(const XmlElement* e, const DrawResult& r, TriangleMesh actual, TriangleMesh dp) {
    if (r.outside) {
      doc_.fail(e, "the shape lies outside the domain [pointmin, pointmax]",
                "move the shape or widen <definition> pointmin/pointmax");
    }
    if (r.clipped) {
      result_.warnings.push_back(
          doc_.where(e).describe() +
          ": the shape extends past the domain [pointmin, pointmax]; the part "
          "outside takes no particles");
    }
    if (pen_.kind == PenKind::kFluid && r.nodes == 0) {
      doc_.fail(e, "this fluid shape takes no lattice node",
                "make it larger than dp (" + format_double(grid_.dp()) + ") or use a smaller dp");
    }
    const bool keep = (pen_.kind == PenKind::kBound && shape_.bound) ||
                      (pen_.kind == PenKind::kFluid && shape_.fluid) ||
                      (pen_.kind == PenKind::kVoid && shape_.empty);
    if (keep) pending_.push_back({std::move(actual), std::move(dp), pen_.code, pen_.kind});
  }

  void draw_box_command(const XmlElement* e) {
    require_pen(e);
    only_children(e, {"boxfill", "point", "size", "endpoint", "layers"});
    BoxShape box;
    std::tie(box.point, box.size) = box_extent(e);
    const XmlElement* fill = required_child(doc_, e, "boxfill");
    static const std::map<std::string, unsigned> faces = {
        {"left", kFaceLeft},     {"right", kFaceRight}, {"front", kFaceFront}, {"back", kFaceBack},
        {"bottom", kFaceBottom}, {"top", kFaceTop},     {"all", kFaceAll}};
    box.solid = false;
    for (const std::string& t : tokens(fill)) {
      if (t == "solid") {
        box.solid = true;
      } else if (const auto it = faces.find(t); it != faces.end()) {
        box.faces |= it->second;
      } else {
        doc_.fail(fill, "unknown box fill \"" + t + "\"",
                  "use solid, or faces joined by |: bottom, top, left, right, front, back, all");
      }
    }
    if (!box.solid && box.faces == 0)
      doc_.fail(fill, "empty <boxfill>", "write solid or a list of faces");
    if (box.solid && box.faces != 0)
      doc_.fail(fill, "<boxfill> mixes solid and faces", "write either solid or faces");
    if (!pen_.transform.axis_aligned() && pen_.transform.uniform_scale() <= 0) {
      doc_.fail(e, "a rotated box under a non-uniform <scale> is not supported yet",
                "scale x, y and z by the same factor, or give the box its final size");
    }
    // <layers vdp="0,1,2"/>: the faces again on the box grown by each value times dp (positive
    // outwards), e.g. a wall three particles thick.
    std::vector<double> layers{0.0};
    if (const XmlElement* l = optional_child(doc_, e, "layers")) {
      if (box.solid && pen_.mode != DrawMode::kFace) {
        doc_.fail(l, "<layers> apply to the faces of a box",
                  "use a face list in <boxfill>, or setdrawmode face");
      }
      layers.clear();
      for (const std::string& t : tokens_of(attr_string(doc_, l, "vdp"), ",")) {
        double v = 0;
        if (!parse_double(t, v) || std::abs(v) > 100) {
          doc_.fail(l, "layer \"" + t + "\" is not a number of dp",
                    "write offsets in dp such as vdp=\"0,1,2\"");
        }
        layers.push_back(v);
      }
      if (layers.empty()) doc_.fail(l, "empty vdp", "write offsets in dp such as vdp=\"0,1,2\"");
    }
    DrawResult r;
    for (const double v : layers) {
      BoxShape layer = box;
      Vec3 lo = box.point, hi = box.point + box.size;
      for (int a = 0; a < 3; ++a) {
        if (lo[a] > hi[a]) std::swap(lo[a], hi[a]);
      }
      const double grow = v * grid_.dp();
      layer.point = lo - Vec3{grow, grow, grow};
      layer.size = (hi - lo) + Vec3{2 * grow, 2 * grow, 2 * grow};
      const DrawResult one = draw_box(grid_, pen_, layer);
      r.nodes += one.nodes;
      r.clipped = r.clipped || one.clipped;
      r.outside = r.outside || (one.outside && layers.size() == 1);
    }
    finish_draw(e, r, box_surface(pen_, box, 0), box_surface(pen_, box, 0.5 * grid_.dp()));
  }

  void draw_cylinder_command(const XmlElement* e) {
    require_pen(e);
    only_children(e, {"point"});
    check_transform_for_curved(e);
    CylinderShape cyl;
    cyl.radius = attr_double(doc_, e, "radius");
    if (!(cyl.radius > 0))
      doc_.fail(e, "radius must be positive", "give radius=\"...\" above zero");
    std::vector<const XmlElement*> points;
    for (const XmlElement* c : active_children(e)) points.push_back(c);
    if (points.size() != 2)
      doc_.fail(e, "a cylinder needs two <point> on its axis", "give the centres of both ends");
    cyl.p1 = attr_vec3(doc_, points[0]);
    cyl.p2 = attr_vec3(doc_, points[1]);
    if (cyl.p1 == cyl.p2)
      doc_.fail(points[1], "the two axis points are the same", "give the centres of both ends");
    if (has_attr(e, "mask")) {
      for (const std::string& t : tokens_of(e->Attribute("mask"))) {
        if (t == "1")
          cyl.mask_first = true;
        else if (t == "2")
          cyl.mask_second = true;
        else
          doc_.fail(e, "mask \"" + t + "\" is not a cylinder cover",
                    "use 1 (cover at the first point), 2 (at the second) or \"1 | 2\"");
      }
    }
    const DrawResult r = draw_cylinder(grid_, pen_, cyl);
    finish_draw(e, r, cylinder_surface(pen_, cyl, 0),
                cylinder_surface(pen_, cyl, 0.5 * grid_.dp()));
  }

  void draw_sphere_command(const XmlElement* e) {
    require_pen(e);
    only_children(e, {"point"});
    check_transform_for_curved(e);
    SphereShape s;
    s.radius = attr_double(doc_, e, "radius");
    if (!(s.radius > 0)) doc_.fail(e, "radius must be positive", "give radius=\"...\" above zero");
    s.centre = attr_vec3(doc_, required_child(doc_, e, "point"));
    const DrawResult r = draw_sphere(grid_, pen_, s);
    finish_draw(e, r, sphere_surface(pen_, s, 0), sphere_surface(pen_, s, 0.5 * grid_.dp()));
  }

  void draw_stl_command(const XmlElement* e) {
    require_pen(e);
    only_children(e, {"drawmove", "drawrotate", "drawscale"});
    const std::string file = attr_string(doc_, e, "file");
    const bool autofill = attr_bool_or(doc_, e, "autofill", false);
    std::filesystem::path path(file);
    if (path.is_relative()) path = std::filesystem::path(doc_.path()).parent_path() / path;
    if (!std::filesystem::exists(path)) {
      doc_.fail(e, "the STL file " + path.string() + " does not exist",
                "check file=\"" + file + "\" (relative paths start at the case XML's folder)");
    }
    TriangleMesh mesh = read_stl(path.string());
    // Own transformation of the file: scale, then rotate (x, y, z), then move; then the pen's.
    Transform own;
    if (const XmlElement* m = optional_child(doc_, e, "drawmove"))
      own = Transform::translation(attr_vec3(doc_, m, false));
    if (const XmlElement* r = optional_child(doc_, e, "drawrotate")) {
      own = own.then_local(Transform::rotation(attr_double_or(doc_, r, "angz", 0), {0, 0, 1}));
      own = own.then_local(Transform::rotation(attr_double_or(doc_, r, "angy", 0), {0, 1, 0}));
      own = own.then_local(Transform::rotation(attr_double_or(doc_, r, "angx", 0), {1, 0, 0}));
    }
    if (const XmlElement* s = optional_child(doc_, e, "drawscale")) {
      own = own.then_local(Transform::scaling(attr_vec3(doc_, s, false, {1, 1, 1})));
    }
    const Transform total = pen_.transform.then_local(own);
    for (Vec3& v : mesh.vertices) v = total.apply(v);
    const std::string source = doc_.where(e).describe() + " (" + path.string() + ")";
    MeshQuery query(mesh, source);
    if (autofill) query.require_closed("autofill");
    const DrawResult r = draw_mesh(grid_, pen_, mesh, query, autofill);
    finish_draw(e, r, mesh, TriangleMesh{});
  }

  void fill_box_command(const XmlElement* e) {
    require_pen(e);
    only_children(e, {"modefill", "point", "size", "endpoint"});
    const Vec3 seed = attr_vec3(doc_, e);
    FillModes modes;
    const XmlElement* mf = required_child(doc_, e, "modefill");
    for (const std::string& t : tokens(mf)) {
      if (t == "void")
        modes.empty = true;
      else if (t == "fluid")
        modes.fluid = true;
      else if (t == "bound")
        modes.bound = true;
      else if (t == "border")
        doc_.fail(mf, "modefill \"border\" is not supported yet", "use void, fluid or bound");
      else
        doc_.fail(mf, "unknown modefill \"" + t + "\"", "use void, fluid or bound joined by |");
    }
    if (!pen_.transform.axis_aligned()) {
      doc_.fail(e, "a rotated <fillbox> is not supported yet", "add <matrixreset/> before it");
    }
    const auto [p, size] = box_extent(e);
    Vec3 lo = pen_.transform.apply(p), hi = pen_.transform.apply(p + size);
    const Vec3 l = min(lo, hi), h = max(lo, hi);
    IndexBox limits;
    for (int a = 0; a < 3; ++a) {
      limits.lo[a] = grid_.snap(a, l[a]);
      limits.hi[a] = grid_.snap(a, h[a]);
    }
    if (grid_.dim() == 2) limits.lo[1] = limits.hi[1] = 0;
    const std::uint64_t n =
        flood_fill(grid_, pen_, pen_.transform.apply(seed), limits, modes, case_.mkfluid_count);
    if (n == 0) {
      doc_.fail(e,
                "the fill took no node: its seed point is outside the box or on a node the "
                "modefill does not allow",
                "put the seed (fillbox x y z) inside the region to fill");
    }
  }

  void shape_out(const XmlElement* e) {
    ShapeOut out;
    out.file = attr_string(doc_, e, "file");
    if (out.file.empty() || out.file.find('/') != std::string::npos) {
      doc_.fail(e, "shapeout file=\"" + out.file + "\" must be a plain name", "e.g. file=\"Tank\"");
    }
    out.actual = shape_.actual;
    out.dp = shape_.dp;
    out.shapes = pending_;
    if (attr_bool_or(doc_, e, "reset", true)) pending_.clear();
    result_.shapeouts.push_back(std::move(out));
  }

  struct ShapeMode {
    bool actual = true, dp = false, bound = true, fluid = false, empty = false;
  };

  const XmlDoc& doc_;
  const CaseDef& case_;
  NodeGrid& grid_;
  Pen pen_;
  ShapeMode shape_;
  std::vector<ShapeRecord> pending_;
  MainlistResult result_;
};

}  // namespace

MainlistResult run_mainlist(const XmlDoc& doc, const CaseDef& c, NodeGrid& grid) {
  const XmlElement* root = doc.root("case");
  const XmlElement* geometry =
      required_child(doc, required_child(doc, root, "casedef"), "geometry");
  const XmlElement* commands = required_child(doc, geometry, "commands");
  const XmlElement* mainlist = required_child(doc, commands, "mainlist");
  return Interpreter(doc, c, grid).run(mainlist);
}

}  // namespace sph::gencase
