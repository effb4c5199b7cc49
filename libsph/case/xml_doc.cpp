#include "case/xml_doc.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/atomic_file.hpp"

namespace sph {

XmlDoc XmlDoc::load(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw IoError(path, "no such file; check the case path");
  }
  XmlDoc d;
  d.path_ = path;
  d.doc_ = std::make_unique<tinyxml2::XMLDocument>();
  const tinyxml2::XMLError err = d.doc_->LoadFile(path.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
      err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
      err == tinyxml2::XML_ERROR_FILE_READ_ERROR) {
    throw IoError(path, "cannot be read (check permissions)");
  }
  if (err != tinyxml2::XML_SUCCESS) {
    SourceLocation at{path, d.doc_->ErrorLineNum(), ""};
    throw InputError(at, std::string("malformed XML: ") + d.doc_->ErrorStr(),
                     "fix the XML syntax at that line");
  }
  return d;
}

XmlDoc XmlDoc::parse(const std::string& text, const std::string& name) {
  XmlDoc d;
  d.path_ = name;
  d.doc_ = std::make_unique<tinyxml2::XMLDocument>();
  if (d.doc_->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    SourceLocation at{name, d.doc_->ErrorLineNum(), ""};
    throw InputError(at, std::string("malformed XML: ") + d.doc_->ErrorStr(),
                     "fix the XML syntax at that line");
  }
  return d;
}

const XmlElement* XmlDoc::root(const char* name) const {
  const XmlElement* r = doc_->RootElement();
  if (r == nullptr || std::string(r->Name()) != name) {
    throw InputError({path_, r ? r->GetLineNum() : 0, r ? r->Name() : ""},
                     std::string("the root element must be <") + name + ">",
                     "is this a DualSPHysics case definition (*_Def.xml)?");
  }
  return r;
}

SourceLocation XmlDoc::where(const XmlElement* e) const {
  return {path_, e ? e->GetLineNum() : 0, e ? e->Name() : ""};
}

void XmlDoc::fail(const XmlElement* e, const std::string& problem, const std::string& fix) const {
  throw InputError(where(e), problem, fix);
}

void XmlDoc::save(const std::string& path) const {
  tinyxml2::XMLPrinter printer;
  doc_->Print(&printer);
  write_file_atomically(path, std::string(printer.CStr(), printer.CStrSize() - 1));
}

bool is_commented_out(const XmlElement* e) {
  return e->Name()[0] == '_';
}

std::vector<const XmlElement*> active_children(const XmlElement* e) {
  std::vector<const XmlElement*> out;
  for (const XmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!is_commented_out(c)) out.push_back(c);
  }
  return out;
}

const XmlElement* optional_child(const XmlDoc& doc, const XmlElement* e, const char* name) {
  const XmlElement* found = nullptr;
  for (const XmlElement* c = e->FirstChildElement(name); c; c = c->NextSiblingElement(name)) {
    if (found) {
      doc.fail(c, std::string("a second <") + name + "> inside <" + e->Name() + ">",
               "keep only one (the first is at line " + std::to_string(found->GetLineNum()) + ")");
    }
    found = c;
  }
  return found;
}

const XmlElement* required_child(const XmlDoc& doc, const XmlElement* e, const char* name) {
  const XmlElement* c = optional_child(doc, e, name);
  if (!c)
    doc.fail(e, std::string("missing <") + name + ">", std::string("add <") + name + "> inside it");
  return c;
}

bool has_attr(const XmlElement* e, const char* name) {
  return e->Attribute(name) != nullptr;
}

void check_attributes(const XmlDoc& doc, const XmlElement* e,
                      std::initializer_list<const char*> allowed) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (name == "comment" || name == "units_comment") continue;
    bool known = false;
    std::string list;
    for (const char* ok : allowed) {
      known = known || name == ok;
      list += list.empty() ? ok : std::string(", ") + ok;
    }
    if (!known) {
      doc.fail(e, "attribute '" + name + "' of <" + e->Name() + "> is not supported",
               list.empty() ? "remove it"
                            : "check the spelling; <" + std::string(e->Name()) + "> takes " + list);
    }
  }
}

std::string attr_string(const XmlDoc& doc, const XmlElement* e, const char* name) {
  const char* v = e->Attribute(name);
  if (!v)
    doc.fail(e, std::string("missing attribute '") + name + "'",
             std::string("add ") + name + "=\"...\"");
  return v;
}

static std::string trim(const std::string& s) {
  auto b = std::find_if_not(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); });
  auto en = std::find_if_not(s.rbegin(), s.rend(), [](unsigned char c) {
              return std::isspace(c);
            }).base();
  return b < en ? std::string(b, en) : std::string();
}

bool parse_double(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* first = t.data();
  if (*first == '+') ++first;
  const auto res = std::from_chars(first, t.data() + t.size(), out);
  return res.ec == std::errc() && res.ptr == t.data() + t.size() && std::isfinite(out);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string token;
  for (std::size_t k = 0; k <= line.size(); ++k) {
    const char ch = k < line.size() ? line[k] : ' ';
    if (ch == ' ' || ch == '\t' || ch == ',' || ch == ';' || ch == '\r') {
      if (!token.empty()) out.push_back(std::move(token));
      token.clear();
    } else {
      token += ch;
    }
  }
  return out;
}

bool parse_int(const std::string& text, long long& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* first = t.data();
  if (*first == '+') ++first;
  const auto res = std::from_chars(first, t.data() + t.size(), out);
  return res.ec == std::errc() && res.ptr == t.data() + t.size();
}

double attr_double(const XmlDoc& doc, const XmlElement* e, const char* name) {
  const std::string v = attr_string(doc, e, name);
  double out = 0;
  if (!parse_double(v, out)) {
    doc.fail(e, std::string("attribute ") + name + "=\"" + v + "\" is not a number",
             "write a plain decimal number such as 0.01 or 1e-3");
  }
  return out;
}

double attr_double_or(const XmlDoc& doc, const XmlElement* e, const char* name, double fallback) {
  return has_attr(e, name) ? attr_double(doc, e, name) : fallback;
}

long long attr_int(const XmlDoc& doc, const XmlElement* e, const char* name) {
  const std::string v = attr_string(doc, e, name);
  long long out = 0;
  if (!parse_int(v, out)) {
    doc.fail(e, std::string("attribute ") + name + "=\"" + v + "\" is not a whole number",
             "write an integer such as 0 or 2");
  }
  return out;
}

long long attr_int_or(const XmlDoc& doc, const XmlElement* e, const char* name,
                      long long fallback) {
  return has_attr(e, name) ? attr_int(doc, e, name) : fallback;
}

bool attr_bool_or(const XmlDoc& doc, const XmlElement* e, const char* name, bool fallback) {
  if (!has_attr(e, name)) return fallback;
  std::string v = trim(e->Attribute(name));
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  doc.fail(e, std::string("attribute ") + name + "=\"" + v + "\" is not a boolean",
           "write true or false");
}

Vec3 attr_vec3(const XmlDoc& doc, const XmlElement* e, bool required, Vec3 fallback) {
  Vec3 v = fallback;
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (required || has_attr(e, names[i])) v[i] = attr_double(doc, e, names[i]);
  }
  return v;
}

std::string format_double(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

}  // namespace sph
