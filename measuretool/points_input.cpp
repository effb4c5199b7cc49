#include "measuretool/points_input.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "core/error.hpp"

namespace sph::measure {

namespace {

/// Splits on blanks, commas and semicolons (empty fields dropped).
std::vector<std::string> split_numbers(std::string_view text) {
  std::vector<std::string> out;
  std::string field;
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r') {
      if (!field.empty()) out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  if (!field.empty()) out.push_back(field);
  return out;
}

/// The whole of `text` as a finite number.
bool to_double(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last && std::isfinite(value);
}

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return u;
}

/// Three numbers from `fields`, or an InputError at `where`.
Vec3 three_numbers(const std::vector<std::string>& fields, const SourceLocation& where,
                   const std::string& what, const std::string& fix) {
  if (fields.size() != 3) {
    throw InputError(where,
                     "expected " + what + " (3 numbers), found " + std::to_string(fields.size()) +
                         " value" + (fields.size() == 1 ? "" : "s"),
                     fix);
  }
  Vec3 v;
  for (int a = 0; a < 3; ++a) {
    if (!to_double(fields[a], v[a])) {
      throw InputError(where, "'" + fields[a] + "' is not a (finite) number", fix);
    }
  }
  return v;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

}  // namespace

std::vector<Vec3> read_points_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path, "cannot open the points file (does it exist and is it readable?)");
  enum class Section { kNone, kPoints, kList };
  Section section = Section::kNone;
  std::vector<Vec3> points;
  std::array<Vec3, 3> list{};  // first point, steps, counts of a POINTSLIST
  int list_lines = 0;
  int list_keyword_line = 0;
  const std::string point_fix = "write one point per line as 'x y z' after a POINTS line";
  const std::string list_fix =
      "a POINTSLIST is followed by three lines: 'x0 y0 z0', 'dx dy dz' and 'nx ny nz'";
  auto finish_list = [&](int line) {
    if (section != Section::kList) return;
    if (list_lines < 3) {
      throw InputError({path, line > 0 ? line : list_keyword_line, ""},
                       "the POINTSLIST of line " + std::to_string(list_keyword_line) + " has " +
                           std::to_string(list_lines) + " of its 3 lines",
                       list_fix);
    }
  };
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string text = trim(std::string_view(raw).substr(0, raw.find('#')));
    if (text.empty()) continue;
    const SourceLocation where{path, line, ""};
    const std::vector<std::string> fields = split_numbers(text);
    const std::string keyword = upper(fields.front());
    if (keyword == "POINTS" || keyword == "POINTSLIST") {
      if (fields.size() > 1) {
        throw InputError(where, "unexpected '" + fields[1] + "' after " + keyword,
                         "put the keyword alone on its line");
      }
      finish_list(0);
      section = keyword == "POINTS" ? Section::kPoints : Section::kList;
      list_lines = 0;
      list_keyword_line = line;
      continue;
    }
    if (keyword == "POINTSENDLIST" || keyword == "POINTSPOS") {
      throw InputError(where, keyword + " is not supported",
                       "give the points with POINTS or POINTSLIST");
    }
    switch (section) {
      case Section::kNone:
        throw InputError(where, "'" + text + "' comes before any POINTS or POINTSLIST line",
                         "start the file with a line POINTS (one point per line follows) or "
                         "POINTSLIST (DualSPHysics MeasureTool format)");
      case Section::kPoints:
        points.push_back(three_numbers(fields, where, "a point 'x y z'", point_fix));
        break;
      case Section::kList: {
        if (list_lines == 3) {
          throw InputError(where, "a POINTSLIST takes exactly 3 lines; this is a 4th", list_fix);
        }
        static const char* const kWhat[] = {"the first point 'x0 y0 z0'", "the steps 'dx dy dz'",
                                            "the counts 'nx ny nz'"};
        list[list_lines] = three_numbers(fields, where, kWhat[list_lines], list_fix);
        if (list_lines == 2) {
          const Vec3& n = list[2];
          double total = 1;
          for (int a = 0; a < 3; ++a) {
            if (!(n[a] >= 1) || n[a] != std::floor(n[a])) {
              throw InputError(where, "count '" + fields[a] + "' is not a whole number >= 1",
                               list_fix);
            }
            total *= n[a];
          }
          if (total > 1e8) {
            throw InputError(where, "the POINTSLIST makes more than 10^8 points",
                             "use fewer or coarser points");
          }
          const auto nx = static_cast<int>(n.x), ny = static_cast<int>(n.y),
                     nz = static_cast<int>(n.z);
          for (int k = 0; k < nz; ++k)
            for (int j = 0; j < ny; ++j)
              for (int i = 0; i < nx; ++i) {
                points.push_back({list[0].x + i * list[1].x, list[0].y + j * list[1].y,
                                  list[0].z + k * list[1].z});
              }
        }
        ++list_lines;
        break;
      }
    }
  }
  if (in.bad()) throw IoError(path, "read error");
  finish_list(line);
  if (points.empty()) {
    throw InputError({path, 0, ""}, "no points in the file",
                     "start it with POINTS and one 'x y z' line per point, or POINTSLIST");
  }
  return points;
}

Vec3 parse_point(const std::string& text, const std::string& option) {
  const std::vector<std::string> fields = split_numbers(text);
  return three_numbers(fields, {option + " '" + text + "'", 0, ""}, "x,y,z",
                       "give the point as x,y,z in metres, e.g. " + option + " 0.5,0,0.2");
}

std::vector<Vec3> parse_line(const std::string& text) {
  const SourceLocation where{"--line '" + text + "'", 0, ""};
  const std::string fix =
      "give the line as x0,y0,z0:x1,y1,z1:n (n points, both ends included), e.g. --line "
      "0,0,0.1:1,0,0.1:11";
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos) {
    throw InputError(where, "expected three parts separated by ':'", fix);
  }
  const Vec3 a = parse_point(text.substr(0, c1), "--line");
  const Vec3 b = parse_point(text.substr(c1 + 1, c2 - c1 - 1), "--line");
  double n = 0;
  const std::string count = trim(text.substr(c2 + 1));
  if (!to_double(count, n) || n < 1 || n != std::floor(n) || n > 1e8) {
    throw InputError(where, "the point count '" + count + "' is not a whole number >= 1", fix);
  }
  const auto points = static_cast<long>(n);
  std::vector<Vec3> out;
  for (long i = 0; i < points; ++i) {
    out.push_back(points == 1 ? a : a + (b - a) * (static_cast<double>(i) / (points - 1)));
  }
  if (points > 1) out.back() = b;
  return out;
}

namespace {

/// "NAME=a:b[:c]": the name (checked) and the parts after '=', `least` to `most` of them;
/// `option` and `fix` for messages.
std::pair<std::string, std::vector<std::string>> named_parts(const std::string& text,
                                                             const std::string& option,
                                                             const std::string& fix,
                                                             std::size_t least, std::size_t most) {
  const SourceLocation where{option + " '" + text + "'", 0, ""};
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, "missing 'NAME='", fix);
  const std::string name = text.substr(0, eq);
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
      throw InputError(where, "the name '" + name + "' holds '" + std::string(1, c) + "'",
                       "use letters, digits, '_', '-' and '.' in gauge names");
    }
  }
  const std::string rest = text.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t from = 0;;) {
    const auto colon = rest.find(':', from);
    parts.push_back(rest.substr(from, colon == std::string::npos ? colon : colon - from));
    if (colon == std::string::npos) break;
    from = colon + 1;
  }
  if (parts.size() < least || parts.size() > most) {
    const std::string expected = least == most
                                     ? std::to_string(least)
                                     : std::to_string(least) + " or " + std::to_string(most);
    throw InputError(where,
                     "expected " + expected + " parts after '=' separated by ':', found " +
                         std::to_string(parts.size()),
                     fix);
  }
  return {name, parts};
}

/// A positive number, else InputError at `where` naming `what` ("the height").
double positive(const std::string& part, const char* what, const SourceLocation& where,
                const std::string& fix) {
  const std::string v = trim(part);
  double x = 0;
  if (!to_double(v, x) || !(x > 0))
    throw InputError(where, std::string(what) + " '" + v + "' is not a positive number", fix);
  return x;
}

}  // namespace

SwlSpec parse_swl(const std::string& text) {
  const SourceLocation where{"--swl '" + text + "'", 0, ""};
  const std::string fix =
      "give it as NAME=x0,y0,z0:x1,y1,z1[:step], walked from the first end (in the water for a "
      "level), e.g. --swl wg1=2.5,0,0:2.5,0,1:0.005";
  auto [name, parts] = named_parts(text, "--swl", fix, 2, 3);
  SwlSpec spec;
  spec.name = name;
  spec.line.start = parse_point(parts[0], "--swl " + spec.name);
  spec.line.end = parse_point(parts[1], "--swl " + spec.name);
  if (spec.line.start == spec.line.end) {
    throw InputError(where, "both ends are the same point", fix);
  }
  if (parts.size() == 3) spec.line.step = positive(parts[2], "the step", where, fix);
  return spec;
}

MaxzSpec parse_maxz(const std::string& text) {
  const SourceLocation where{"--maxz '" + text + "'", 0, ""};
  const std::string fix =
      "give it as NAME=x,y,z:height[:distlimit], the column's foot, its height and the distance "
      "from its axis (default dp), e.g. --maxz crest=4.2,0,0.3:0.5:0.02";
  auto [name, parts] = named_parts(text, "--maxz", fix, 2, 3);
  MaxzSpec spec;
  spec.name = name;
  spec.column.point0 = parse_point(parts[0], "--maxz " + spec.name);
  spec.column.height = positive(parts[1], "the height", where, fix);
  if (parts.size() == 3) spec.column.dist_limit = positive(parts[2], "the distance", where, fix);
  return spec;
}

RunupSpec parse_runup(const std::string& text) {
  const SourceLocation where{"--runup '" + text + "'", 0, ""};
  const std::string fix =
      "give it as NAME=x0,y0,z0:x1,y1,z1[:distlimit], a line up the slope from below the still "
      "water level, and the distance from it (default dp), e.g. --runup r=3.2,0,0.1:4,0,0.5:0.03";
  auto [name, parts] = named_parts(text, "--runup", fix, 2, 3);
  RunupSpec spec;
  spec.name = name;
  spec.line.point0 = parse_point(parts[0], "--runup " + spec.name);
  spec.line.point2 = parse_point(parts[1], "--runup " + spec.name);
  if (spec.line.point0 == spec.line.point2)
    throw InputError(where, "both ends are the same point", fix);
  if (parts.size() == 3) spec.line.dist_limit = positive(parts[2], "the distance", where, fix);
  return spec;
}

FlowSpec parse_flow(const std::string& text) {
  const SourceLocation where{"--flow '" + text + "'", 0, ""};
  const std::string fix =
      "give it as NAME=x,y,z:nx,ny,nz, a point of the section and the direction the flow is "
      "counted in, e.g. --flow crest=4,0,0.5:1,0,0";
  auto [name, parts] = named_parts(text, "--flow", fix, 2, 2);
  FlowSpec spec;
  spec.name = name;
  spec.section.point = parse_point(parts[0], "--flow " + spec.name);
  const Vec3 n = parse_point(parts[1], "--flow " + spec.name);
  if (!(norm(n) > 0)) throw InputError(where, "the normal is zero", fix);
  spec.section.normal = n * (1.0 / norm(n));
  return spec;
}

}  // namespace sph::measure
