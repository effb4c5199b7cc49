#pragma once
// Builds case XML text for tests: a standard header and parameters around a mainlist.

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/scratch_dirs.hpp"

namespace sph::test {

struct CaseText {
  std::string dp = "0.01";
  std::string pointmin = R"(x="-1" y="0" z="-1")";
  std::string pointmax = R"(x="4.5" y="0" z="3.5")";
  std::string constants_extra;  ///< appended inside <constantsdef>
  std::string casedef_extra;    ///< appended inside <casedef>
  std::string mainlist;
  std::string parameters =
      R"(<parameter key="TimeMax" value="1"/><parameter key="TimeOut" value="0.1"/>)";
  std::string execution_extra;  ///< appended inside <execution>
  std::string constants =
      R"(<gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/>)"
      R"(<gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/>)"
      R"(<speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/>)";

  std::string str() const {
    return "<?xml version=\"1.0\"?>\n<case>\n<casedef>\n<constantsdef>" + constants +
           constants_extra + "</constantsdef>\n<mkconfig boundcount=\"240\" fluidcount=\"9\"/>\n" +
           "<geometry>\n<definition dp=\"" + dp + "\">\n<pointmin " + pointmin + "/>\n<pointmax " +
           pointmax + "/>\n</definition>\n<commands>\n<mainlist>\n" + mainlist +
           "\n</mainlist>\n</commands>\n</geometry>\n" + casedef_extra +
           "</casedef>\n<execution>\n<parameters>\n" + parameters + "\n</parameters>\n" +
           execution_extra + "</execution>\n</case>\n";
  }
};

/// A fresh empty directory under the test temp dir, private to this process (ctest runs
/// tests in parallel, one process each), removed at exit when every test passed.
inline std::string fresh_dir(const std::string& name) {
  return ScratchDirs::instance().fresh(name).string();
}

inline std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace sph::test
