#pragma once
// A loaded XML file with line numbers, and strict typed access to its attributes. Every
// failure is an InputError naming the file, the line and the element.

#include <tinyxml2.h>

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/vec3.hpp"

namespace sph {

using XmlElement = tinyxml2::XMLElement;

class XmlDoc {
 public:
  /// Parses `path`; a missing file is an IoError, malformed XML an InputError with its line.
  static XmlDoc load(const std::string& path);
  /// Parses XML text (for tests); `name` stands for the file in messages.
  static XmlDoc parse(const std::string& text, const std::string& name);

  const std::string& path() const { return path_; }
  tinyxml2::XMLDocument& doc() { return *doc_; }
  const tinyxml2::XMLDocument& doc() const { return *doc_; }
  /// The root element, which must be named `name`.
  const XmlElement* root(const char* name) const;

  SourceLocation where(const XmlElement* e) const;
  /// Throws an InputError located at `e`.
  [[noreturn]] void fail(const XmlElement* e, const std::string& problem,
                         const std::string& fix) const;

  /// Writes the document to `path` through a temporary file renamed when complete.
  void save(const std::string& path) const;

 private:
  XmlDoc() = default;
  std::string path_;
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
};

/// True for elements the format treats as commented out (name starting with '_').
bool is_commented_out(const XmlElement* e);

/// The element's children that are not commented out, in document order.
std::vector<const XmlElement*> active_children(const XmlElement* e);
/// The single active child named `name`, or nullptr; two of them is an error.
const XmlElement* optional_child(const XmlDoc& doc, const XmlElement* e, const char* name);
/// Like optional_child but a missing child is an error.
const XmlElement* required_child(const XmlDoc& doc, const XmlElement* e, const char* name);

bool has_attr(const XmlElement* e, const char* name);
/// Fails on an attribute outside `allowed` (comment and units_comment are always allowed),
/// so a misspelt attribute is reported instead of read as absent.
void check_attributes(const XmlDoc& doc, const XmlElement* e,
                      std::initializer_list<const char*> allowed);
std::string attr_string(const XmlDoc& doc, const XmlElement* e, const char* name);
double attr_double(const XmlDoc& doc, const XmlElement* e, const char* name);
double attr_double_or(const XmlDoc& doc, const XmlElement* e, const char* name, double fallback);
long long attr_int(const XmlDoc& doc, const XmlElement* e, const char* name);
long long attr_int_or(const XmlDoc& doc, const XmlElement* e, const char* name, long long fallback);
/// "true"/"false"/"1"/"0" (case-insensitive).
bool attr_bool_or(const XmlDoc& doc, const XmlElement* e, const char* name, bool fallback);
/// Attributes x, y, z; each missing one is `fallback`'s component, or an error when required.
Vec3 attr_vec3(const XmlDoc& doc, const XmlElement* e, bool required = true, Vec3 fallback = {});

/// Strict number parsing: the whole text must be a finite number.
bool parse_double(const std::string& text, double& out);
bool parse_int(const std::string& text, long long& out);

/// The fields of one line of a data table (motion files, floating time series): the words
/// between spaces, tabs, commas, semicolons or carriage returns.
std::vector<std::string> split_fields(const std::string& line);

/// Formats a double so that it reads back to the same value (shortest round-trip form).
std::string format_double(double v);

}  // namespace sph
