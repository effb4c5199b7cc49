#pragma once
// Typed errors that carry where the problem is (file, line, element) and what to do about it.
// Thrown inside the library; each tool's main turns them into one message and an exit code.

#include <stdexcept>
#include <string>

namespace sph {

/// Where an input problem sits: a file and, for XML, a line and an element name.
struct SourceLocation {
  std::string file;
  int line = 0;         ///< 0 when unknown (binary files)
  std::string element;  ///< XML element or dataset name; empty when not applicable

  /// "case.xml:12 <drawbox>" style prefix, or just the file.
  std::string describe() const;
};

/// Base of every Breakwater error; `what()` is the full user-facing message.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Bad user input (XML, STL, parameters): names where, what is wrong and what to change.
class InputError : public Error {
 public:
  InputError(const SourceLocation& where, const std::string& problem, const std::string& fix);
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

/// A file that cannot be read or written, or whose content is corrupt.
class IoError : public Error {
 public:
  IoError(const std::string& path, const std::string& problem);
};

/// Exit codes shared by all tools.
/// kExitStopped: the solver stopped the run early (PartsOutMax / MinFluidStop).
enum ExitCode : int {
  kExitOk = 0,
  kExitInput = 2,
  kExitIo = 3,
  kExitInternal = 4,
  kExitStopped = 5
};

/// Runs `body` and turns any exception into one "tool: error: ..." line on stderr and an exit code.
template <class F>
int run_guarded(const char* tool, F&& body);

}  // namespace sph

#include "core/error_impl.hpp"
