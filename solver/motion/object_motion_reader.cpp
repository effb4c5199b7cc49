#include "solver/motion/object_motion_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

namespace sph::solver {
namespace xml_detail {

void check_children(const XmlDoc& doc, const XmlElement* e,
                    std::initializer_list<const char*> allowed) {
  for (const XmlElement* c : active_children(e)) {
    bool known = false;
    std::string list;
    for (const char* ok : allowed) {
      known = known || std::string(c->Name()) == ok;
      list += (list.empty() ? "<" : ", <") + std::string(ok) + ">";
    }
    if (!known) {
      doc.fail(c, "<" + std::string(c->Name()) + "> inside <" + e->Name() + "> is not supported",
               list.empty() ? "remove it"
                            : "check the spelling; <" + std::string(e->Name()) + "> takes " + list);
    }
  }
}

double child_value_or(const XmlDoc& doc, const XmlElement* e, const char* name, double fallback) {
  const XmlElement* c = optional_child(doc, e, name);
  if (!c) return fallback;
  check_attributes(doc, c, {"value"});
  return attr_double(doc, c, "value");
}

double child_value(const XmlDoc& doc, const XmlElement* e, const char* name) {
  const XmlElement* c = required_child(doc, e, name);
  check_attributes(doc, c, {"value"});
  return attr_double(doc, c, "value");
}

Vec3 child_vec3(const XmlDoc& doc, const XmlElement* e, const char* name, bool required,
                Vec3 fallback) {
  const XmlElement* c = required ? required_child(doc, e, name) : optional_child(doc, e, name);
  if (!c) return fallback;
  check_attributes(doc, c, {"x", "y", "z"});
  return attr_vec3(doc, c);
}

const XmlElement* find_path(const XmlDoc& doc, std::initializer_list<const char*> path) {
  const XmlElement* e = doc.root("case");
  for (const char* name : path) {
    e = optional_child(doc, e, name);
    if (!e) return nullptr;
  }
  return e;
}

bool is_active(const XmlDoc& doc, const XmlElement* e) {
  return attr_bool_or(doc, e, "active", true);
}

}  // namespace xml_detail

namespace {

using namespace xml_detail;

constexpr double kDegree = std::numbers::pi / 180;

struct SegmentType {
  const char* name;
  SegmentKind kind;
};
constexpr SegmentType kSegmentTypes[] = {
    {"wait", SegmentKind::kWait},           {"mvnull", SegmentKind::kNull},
    {"mvrect", SegmentKind::kRect},         {"mvrectace", SegmentKind::kRectAce},
    {"mvrot", SegmentKind::kRot},           {"mvrotace", SegmentKind::kRotAce},
    {"mvrectsinu", SegmentKind::kRectSinu}, {"mvrotsinu", SegmentKind::kRotSinu},
    {"mvrectfile", SegmentKind::kRectFile}, {"mvrotfile", SegmentKind::kRotFile},
    {"mvfile", SegmentKind::kRectFile}};  // mvfile: mvrectfile's DualSPHysics 4 name
constexpr const char* kNotYet[] = {"mvcir", "mvcirace", "mvcirsinu", "mvpredef"};

/// <file name fields fieldtime ...>: a table of time against `columns` values (their field
/// indices in `value_fields`, -1 for none: 0), read from the file relative to the case's folder.
/// Fields are separated by spaces, tabs, commas or semicolons; lines before the first numeric
/// one are headers.
std::shared_ptr<const MotionTable> read_table(const XmlDoc& doc, const XmlElement* f,
                                              int default_fields,
                                              std::initializer_list<const char*> value_names,
                                              std::initializer_list<int> defaults, double scale) {
  std::vector<const char*> allowed = {"name", "fields", "fieldtime"};
  for (const char* n : value_names) allowed.push_back(n);
  for (const tinyxml2::XMLAttribute* a = f->FirstAttribute(); a; a = a->Next()) {
    bool ok = false;
    for (const char* n : allowed) ok = ok || std::string(a->Name()) == n;
    if (!ok)
      doc.fail(f, std::string("attribute ") + a->Name() + " of <file> is not supported",
               "<file> takes name, fields, fieldtime and the value fields");
  }
  const std::string name = attr_string(doc, f, "name");
  const std::filesystem::path path = std::filesystem::path(doc.path()).parent_path() / name;
  const int fields = static_cast<int>(attr_int_or(doc, f, "fields", default_fields));
  const int field_time = static_cast<int>(attr_int_or(doc, f, "fieldtime", 0));
  std::vector<int> value_fields;
  auto d = defaults.begin();
  for (const char* n : value_names)
    value_fields.push_back(static_cast<int>(attr_int_or(doc, f, n, *d++)));
  for (int k : value_fields)
    if (k >= fields || field_time < 0 || field_time >= fields)
      doc.fail(f, "a field index is not below fields=\"" + std::to_string(fields) + "\"",
               "number the fields of each line from 0");
  std::ifstream in(path);
  if (!in)
    doc.fail(f, "the motion file " + path.string() + " cannot be read",
             "put it next to the case XML (gencase copies it into the run directory)");
  auto table = std::make_shared<MotionTable>();
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::vector<double> v;
    bool numeric = true;
    for (const std::string& token : split_fields(line)) {
      double x = 0;
      if (!parse_double(token, x)) numeric = false;
      v.push_back(x);
    }
    if (v.empty()) continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    if (!numeric) {
      if (table->time.empty()) continue;  // a header
      doc.fail(f, where + " is not a line of numbers",
               "give " + std::to_string(fields) + " numbers per line after the header");
    }
    if (static_cast<int>(v.size()) < fields)
      doc.fail(
          f, where + " has " + std::to_string(v.size()) + " fields, not " + std::to_string(fields),
          "give fields=\"..\" the number of values per line");
    const double t = v[static_cast<std::size_t>(field_time)];
    if (!table->time.empty() && !(t > table->time.back()))
      doc.fail(f, where + ": time " + format_double(t) + " does not increase",
               "sort the file by time, one line per time");
    Vec3 value{};
    for (std::size_t k = 0; k < value_fields.size(); ++k)
      if (value_fields[k] >= 0)
        value[static_cast<int>(k)] = v[static_cast<std::size_t>(value_fields[k])] * scale;
    table->time.push_back(t);
    table->value.push_back(value);
  }
  if (table->time.size() < 2)
    doc.fail(f, "the motion file " + path.string() + " holds fewer than two times",
             "give the motion at two times at least");
  return table;
}

/// <name ang="..."/> (or another attribute), converted to radians when `degrees`.
double angle_child(const XmlDoc& doc, const XmlElement* e, const char* name, const char* attr,
                   bool degrees) {
  const XmlElement* c = required_child(doc, e, name);
  check_attributes(doc, c, {attr});
  return attr_double(doc, c, attr) * (degrees ? kDegree : 1.0);
}

void read_axis(const XmlDoc& doc, const XmlElement* e, MotionSegment& s) {
  s.axis_p1 = child_vec3(doc, e, "axisp1", true);
  s.axis_p2 = child_vec3(doc, e, "axisp2", true);
  if (!(norm(s.axis_p2 - s.axis_p1) > 0)) {
    doc.fail(optional_child(doc, e, "axisp2"),
             "axisp1 and axisp2 are the same point: the rotation axis has no direction",
             "give two different points on the axis");
  }
}

MotionSegment read_segment(const XmlDoc& doc, const XmlElement* e, SegmentKind kind) {
  MotionSegment s;
  s.kind = kind;
  s.line = e->GetLineNum();
  if (kind == SegmentKind::kNull) {
    check_attributes(doc, e, {"id"});
    check_children(doc, e, {});
  } else {
    check_attributes(doc, e, {"id", "duration", "next", "anglesunits"});
    s.duration = attr_double(doc, e, "duration");
    s.next = static_cast<int>(attr_int_or(doc, e, "next", 0));
    if (s.next < 0)
      doc.fail(e, "next=" + std::to_string(s.next) + " is negative",
               "give the id of the next segment, or leave next out");
  }
  s.id = static_cast<int>(attr_int(doc, e, "id"));
  if (s.id <= 0)
    doc.fail(e, "segment id=" + std::to_string(s.id) + " must be above zero",
             "number the segments 1, 2, ...");
  bool degrees = true;
  if (has_attr(e, "anglesunits")) {
    const std::string u = attr_string(doc, e, "anglesunits");
    if (u != "degrees" && u != "radians") {
      doc.fail(e, "anglesunits=\"" + u + "\" is not understood",
               "write anglesunits=\"degrees\" or \"radians\"");
    }
    degrees = u == "degrees";
  }
  switch (kind) {
    case SegmentKind::kWait:
      check_children(doc, e, {});
      if (s.duration < 0)
        doc.fail(e, "a wait with negative duration", "give a duration of zero or more seconds");
      break;
    case SegmentKind::kNull:
      break;
    case SegmentKind::kRect:
      check_children(doc, e, {"vel"});
      s.vel = child_vec3(doc, e, "vel", true);
      break;
    case SegmentKind::kRectAce:
      check_children(doc, e, {"ace", "velini"});
      s.ace = child_vec3(doc, e, "ace", true);
      s.vel_prev = optional_child(doc, e, "velini") == nullptr;
      s.vel = child_vec3(doc, e, "velini", false);
      break;
    case SegmentKind::kRot:
      check_children(doc, e, {"vel", "axisp1", "axisp2"});
      s.ang_vel = angle_child(doc, e, "vel", "ang", degrees);
      read_axis(doc, e, s);
      break;
    case SegmentKind::kRotAce:
      check_children(doc, e, {"ace", "velini", "axisp1", "axisp2"});
      s.ang_ace = angle_child(doc, e, "ace", "ang", degrees);
      s.vel_prev = optional_child(doc, e, "velini") == nullptr;
      if (!s.vel_prev) s.ang_vel = angle_child(doc, e, "velini", "ang", degrees);
      read_axis(doc, e, s);
      break;
    case SegmentKind::kRectSinu:
      check_children(doc, e, {"freq", "ampl", "phase"});
      s.freq = child_vec3(doc, e, "freq", true);
      s.ampl = child_vec3(doc, e, "ampl", true);
      s.phase_prev = optional_child(doc, e, "phase") == nullptr;
      s.phase = child_vec3(doc, e, "phase", false) * (degrees ? kDegree : 1.0);
      break;
    case SegmentKind::kRectFile:
      check_children(doc, e, {"file"});
      s.table = read_table(doc, required_child(doc, e, "file"), 4, {"fieldx", "fieldy", "fieldz"},
                           {1, 2, 3}, 1.0);
      break;
    case SegmentKind::kRotFile:
      check_children(doc, e, {"file", "axisp1", "axisp2"});
      s.table = read_table(doc, required_child(doc, e, "file"), 2, {"fieldang"}, {1},
                           degrees ? kDegree : 1.0);
      read_axis(doc, e, s);
      break;
    case SegmentKind::kRotSinu:
      check_children(doc, e, {"freq", "ampl", "phase", "axisp1", "axisp2"});
      s.freq.x = angle_child(doc, e, "freq", "v", false);
      s.ampl.x = angle_child(doc, e, "ampl", "v", degrees);
      s.phase_prev = optional_child(doc, e, "phase") == nullptr;
      if (!s.phase_prev) s.phase.x = angle_child(doc, e, "phase", "v", degrees);
      read_axis(doc, e, s);
      break;
  }
  return s;
}

std::string id_list(const std::vector<MotionSegment>& segs) {
  std::string list;
  for (const MotionSegment& s : segs) list += (list.empty() ? "" : ", ") + std::to_string(s.id);
  return list.empty() ? "none" : list;
}

std::unique_ptr<ObjectMotion> read_objreal(const XmlDoc& doc, const XmlElement* o, int mkbound,
                                           double horizon, std::vector<std::string>& warnings) {
  std::vector<MotionSegment> segs;
  std::vector<MotionEvent> events;
  std::vector<const XmlElement*> begins, seg_elements;
  for (const XmlElement* e : active_children(o)) {
    const std::string name = e->Name();
    if (name == "begin") {
      check_attributes(doc, e, {"mov", "start", "finish"});
      MotionEvent ev;
      ev.mov = static_cast<int>(attr_int(doc, e, "mov"));
      ev.start = attr_double(doc, e, "start");
      ev.finish = attr_double_or(doc, e, "finish", -1);
      ev.line = e->GetLineNum();
      if (ev.start < 0)
        doc.fail(e, "start=" + format_double(ev.start) + " is before the run begins",
                 "give a start of 0 or later");
      if (has_attr(e, "finish") && ev.finish < ev.start) {
        doc.fail(
            e, "finish=" + format_double(ev.finish) + " is before start=" + format_double(ev.start),
            "give a finish after the start, or leave finish out");
      }
      events.push_back(ev);
      begins.push_back(e);
      continue;
    }
    const SegmentType* type = nullptr;
    for (const SegmentType& t : kSegmentTypes) {
      if (name == t.name) type = &t;
    }
    if (!type) {
      for (const char* later : kNotYet) {
        if (name == later)
          doc.fail(e, "motion segment <" + name + "> is not supported yet",
                   "use wait, mvrect, mvrectace, mvrot, mvrotace, mvrectsinu, mvrotsinu, "
                   "mvrectfile (or mvfile), mvrotfile or mvnull");
      }
      if (name == "obj" || name == "objreal") {
        doc.fail(e, "nested motion objects (<" + name + "> inside <objreal>) are not supported yet",
                 "give each mkbound its own <objreal>");
      }
      doc.fail(e, "unknown motion segment type <" + name + ">: not supported",
               "the types are wait, mvrect, mvrectace, mvrot, mvrotace, mvrectsinu, mvrotsinu, "
               "mvrectfile (or mvfile), mvrotfile, mvnull and <begin>");
    }
    MotionSegment s = read_segment(doc, e, type->kind);
    for (std::size_t i = 0; i < segs.size(); ++i) {
      if (segs[i].id == s.id) {
        doc.fail(e, "a second segment with id=" + std::to_string(s.id),
                 "give each segment its own id (the other is at line " +
                     std::to_string(segs[i].line) + ")");
      }
    }
    segs.push_back(s);
    seg_elements.push_back(e);
  }
  auto exists = [&](int id) {
    for (const MotionSegment& s : segs) {
      if (s.id == id) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (segs[i].next != 0 && !exists(segs[i].next)) {
      doc.fail(seg_elements[i],
               "next=" + std::to_string(segs[i].next) +
                   " refers to no segment of objreal ref=" + std::to_string(mkbound),
               "use one of the ids " + id_list(segs) + ", or leave next out to stop there");
    }
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (!exists(events[i].mov)) {
      doc.fail(begins[i],
               "mov=" + std::to_string(events[i].mov) +
                   " refers to no segment of objreal ref=" + std::to_string(mkbound),
               "use one of the ids " + id_list(segs));
    }
  }
  if (events.empty()) {
    warnings.push_back(doc.where(o).describe() + ": objreal ref=" + std::to_string(mkbound) +
                       " has no <begin>, so it never moves");
  }
  try {
    return std::make_unique<ObjectMotion>(mkbound, std::move(segs), std::move(events), horizon);
  } catch (const std::invalid_argument& e) {
    doc.fail(o, e.what(), "change the segments of objreal ref=" + std::to_string(mkbound));
  }
}

}  // namespace

std::vector<std::unique_ptr<ObjectMotion>> read_object_motions(const XmlDoc& doc, const CaseDef& c,
                                                               double horizon,
                                                               std::vector<std::string>& warnings) {
  std::vector<std::unique_ptr<ObjectMotion>> out;
  const XmlElement* motion = find_path(doc, {"casedef", "motion"});
  if (!motion) return out;
  for (const XmlElement* o : active_children(motion)) {
    if (std::string(o->Name()) != "objreal") {
      doc.fail(o, "<" + std::string(o->Name()) + "> inside <motion> is not supported yet",
               "describe each moving mkbound with its own <objreal ref=\"MKBOUND\">");
    }
    check_attributes(doc, o, {"ref"});
    const int mkbound = static_cast<int>(attr_int(doc, o, "ref"));
    if (mkbound < 0 || mkbound >= c.mkbound_count) {
      doc.fail(o, "objreal ref=" + std::to_string(mkbound) + " is not a boundary mk",
               "use an mkbound from 0 to " + std::to_string(c.mkbound_count - 1));
    }
    for (const auto& prev : out) {
      if (prev->mkbound() == mkbound)
        doc.fail(o, "mkbound " + std::to_string(mkbound) + " has two <objreal>", "merge them");
    }
    out.push_back(read_objreal(doc, o, mkbound, horizon, warnings));
  }
  return out;
}

}  // namespace sph::solver
