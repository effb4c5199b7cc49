// Bad case XML: each class gives an InputError naming the file, the line and what to change.

#include <gtest/gtest.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "case/case_reader.hpp"
#include "support/case_text.hpp"

namespace sph {
namespace {

/// Expects read_case to throw an InputError at `line` whose message contains `words`.
void expect_error(const std::string& xml, int line, const std::string& words) {
  try {
    read_case(XmlDoc::parse(xml, "bad.xml"));
    ADD_FAILURE() << "no error; expected: " << words;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad.xml"), std::string::npos) << msg;
    if (line > 0) {
      EXPECT_EQ(e.where().line, line) << msg;
    }
  }
}

/// The line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(CaseErrors, MalformedXmlNamesTheLine) {
  std::string xml = test::CaseText{}.str();
  xml.replace(xml.find("</mainlist>"), 11, "</mainlst>");
  try {
    XmlDoc::parse(xml, "bad.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed XML"), std::string::npos);
    EXPECT_GT(e.where().line, 1);
  }
}

TEST(CaseErrors, UnknownElementIsNotSupported) {
  test::CaseText t;
  t.constants_extra = "\n<viscosity value=\"1\"/>";
  const std::string xml = t.str();
  expect_error(xml, line_of(xml, "<viscosity"), "not supported");
}

/// A case with `floating` inside <floatings>; the error's line is the line of `at`.
void expect_floating_error(const std::string& floating, const std::string& at,
                           const std::string& words, const std::string& motion = "") {
  test::CaseText t;
  t.casedef_extra = motion + "<floatings>\n" + floating + "\n</floatings>";
  const std::string xml = t.str();
  expect_error(xml, line_of(xml, at), words);
}

TEST(CaseErrors, FloatingBodiesAreRead) {
  test::CaseText t;
  t.casedef_extra =
      "<floatings>\n<floating mkbound=\"1\" rhopbody=\"500\">\n<center x=\"1\" y=\"2\" "
      "z=\"3\"/>\n<inertia x=\"1\" y=\"2\" z=\"3\"/>\n<rotationDOF x=\"0\"/>\n<linearvel "
      "z=\"0.5\"/>\n<linearforce x=\"2\"/>\n</floating>\n<floating mkbound=\"2\"><massbody "
      "value=\"3\"/></floating>\n</floatings>";
  const CaseDef c = read_case(XmlDoc::parse(t.str(), "good.xml"));
  ASSERT_EQ(c.floatings.size(), 2u);
  const FloatingDef& f = c.floatings[0];
  EXPECT_EQ(*f.rhopbody, 500);
  EXPECT_EQ(f.center->z, 3);
  EXPECT_EQ((*f.inertia)[4], 2);
  EXPECT_EQ(f.rotation_dof[0], 0);
  EXPECT_EQ(f.rotation_dof[1], 1);
  ASSERT_EQ(f.linearvel.time.size(), 1u);  // a constant: one row
  EXPECT_FALSE(f.linearvel.at(3)[0].has_value());
  EXPECT_EQ(*f.linearvel.at(3)[2], 0.5);
  EXPECT_EQ(f.linearforce.load_at(7).x, 2);
  EXPECT_TRUE(f.angularvel.empty());
  EXPECT_EQ(*c.floatings[1].massbody, 3);
  EXPECT_EQ(c.floating_of(2), &c.floatings[1]);
  EXPECT_EQ(c.floating_of(0), nullptr);
}

TEST(CaseErrors, FloatingRelativeWeightIsADensityOverRhop0) {
  test::CaseText t;
  t.casedef_extra = "<floatings><floating mkbound=\"1\" relativeweight=\"0.68\"/></floatings>";
  const CaseDef c = read_case(XmlDoc::parse(t.str(), "good.xml"));
  ASSERT_EQ(c.floatings.size(), 1u);
  EXPECT_DOUBLE_EQ(*c.floatings[0].rhopbody, 0.68 * c.constants.rhop0);
  expect_floating_error("<floating mkbound=\"1\" relativeweight=\"0.5\" rhopbody=\"500\"/>",
                        "<floating ", "both rhopbody and relativeweight");
  expect_floating_error("<floating mkbound=\"1\" relativeweight=\"-1\"/>", "<floating ",
                        "must be positive");
}

TEST(CaseErrors, FloatingWithoutMass) {
  expect_floating_error("<floating mkbound=\"1\"/>", "<floating ", "has no mass");
}

TEST(CaseErrors, FloatingMkOutOfRange) {
  expect_floating_error("<floating mkbound=\"240\" rhopbody=\"500\"/>", "<floating ",
                        "not a boundary mk");
}

TEST(CaseErrors, FloatingTwice) {
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"500\"/>\n<floating mkbound=\"1\" rhopbody=\"9\"/>",
      "rhopbody=\"9\"", "has two <floating>");
}

TEST(CaseErrors, FloatingAndMoving) {
  expect_floating_error("<floating mkbound=\"1\" rhopbody=\"500\"/>", "<floating ",
                        "both floating and in <motion>",
                        "<motion><objreal ref=\"1\"><begin mov=\"1\"/></objreal></motion>\n");
}

TEST(CaseErrors, FloatingMassNotPositive) {
  expect_floating_error("<floating mkbound=\"1\">\n<massbody value=\"-2\"/>\n</floating>",
                        "<massbody", "must be positive");
  expect_floating_error("<floating mkbound=\"1\" rhopbody=\"0\"/>", "<floating ",
                        "must be positive");
}

TEST(CaseErrors, FloatingInertiaNotPositiveDefinite) {
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<inertia x=\"1\" y=\"-1\" z=\"1\"/>\n</floating>",
      "<inertia", "not positive definite");
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<inertiafull v11=\"1\" v12=\"2\" v13=\"0\" "
      "v21=\"2\" v22=\"1\" v23=\"0\" v31=\"0\" v32=\"0\" v33=\"1\"/>\n</floating>",
      "<inertiafull", "not positive definite");
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<inertiafull v11=\"1\" v12=\"0.1\" v13=\"0\" "
      "v21=\"0\" v22=\"1\" v23=\"0\" v31=\"0\" v32=\"0\" v33=\"1\"/>\n</floating>",
      "<inertiafull", "not symmetric");
}

TEST(CaseErrors, FloatingMaskNotZeroOrOne) {
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<translationDOF x=\"2\"/>\n</floating>",
      "<translationDOF", "is not a mask");
}

TEST(CaseErrors, FloatingInlineSeriesAreRead) {
  test::CaseText t;
  t.casedef_extra =
      "<floatings><floating mkbound=\"1\" rhopbody=\"5\">\n<linearvel>\n"
      "<vel time=\"0\" x=\"0\" z=\"1\"/>\n<vel time=\"1\" x=\"2\" y=\"none\" z=\"3\"/>\n"
      "<vel time=\"1\" x=\"5\"/>\n</linearvel>\n<angularforce><force time=\"0.5\" y=\"4\"/>"
      "</angularforce>\n</floating></floatings>";
  const CaseDef c = read_case(XmlDoc::parse(t.str(), "good.xml"));
  const FloatingSeries& v = c.floatings[0].linearvel;
  ASSERT_EQ(v.time.size(), 3u);
  EXPECT_EQ(*v.at(-1)[0], 0);  // before the first row: the first
  EXPECT_DOUBLE_EQ(*v.at(0.25)[0], 0.5);
  EXPECT_DOUBLE_EQ(*v.at(0.25)[2], 1.5);
  EXPECT_FALSE(v.at(0.25)[1].has_value());  // given by neither row: free
  EXPECT_EQ(*v.at(1)[0], 5);                // the jump's later row
  EXPECT_FALSE(v.at(2)[2].has_value());     // the last row leaves z free
  EXPECT_EQ(c.floatings[0].angularforce.load_at(0).y, 4);
  EXPECT_EQ(c.floatings[0].angularforce.load_at(0).x, 0);
}

TEST(CaseErrors, FloatingSeriesErrors) {
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<linearvel>\n<vel time=\"1\" x=\"0\"/>\n"
      "<vel time=\"0.5\" x=\"1\"/>\n</linearvel>\n</floating>",
      "<vel time=\"0.5\"", "is before the row above's");
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<linearvel x=\"1\">\n<vel time=\"0\" "
      "x=\"0\"/>\n</linearvel>\n</floating>",
      "<linearvel", "mixes forms");
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<linearforce>\n<vel time=\"0\" "
      "x=\"0\"/>\n</linearforce>\n</floating>",
      "<vel", "inside <linearforce> is not supported");
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<linearvel file=\"missing_v.csv\"/>\n"
      "</floating>",
      "<linearvel", "cannot be read");
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<linearvel file=\"../v.csv\"/>\n</floating>",
      "<linearvel", "is not a path below the case's folder");
}

TEST(CaseErrors, FloatingSeriesFileIsReadWithItsLineNamed) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("breakwater_series_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "v.csv") << "time;vx;vy;vz\n0;0;0;0\n0.5;1;0;-1\n1;1;0;-1\n";
  std::ofstream(dir / "bad.csv") << "time;vx;vy;vz\n0;0;0;0\n0.5;1;x;-1\n";
  test::CaseText t;
  t.casedef_extra =
      "<floatings><floating mkbound=\"1\" rhopbody=\"5\"><linearvel file=\"v.csv\"/>"
      "</floating></floatings>";
  const std::string good = (dir / "good.xml").string();
  const CaseDef c = read_case(XmlDoc::parse(t.str(), good));
  const FloatingSeries& v = c.floatings[0].linearvel;
  EXPECT_EQ(v.file, "v.csv");
  ASSERT_EQ(v.time.size(), 3u);
  EXPECT_DOUBLE_EQ(*v.at(0.25)[0], 0.5);
  EXPECT_DOUBLE_EQ(*v.at(0.75)[2], -1);
  t.casedef_extra =
      "<floatings><floating mkbound=\"1\" rhopbody=\"5\"><linearvel file=\"bad.csv\"/>"
      "</floating></floatings>";
  try {
    read_case(XmlDoc::parse(t.str(), good));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3 is not a line of four numbers"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(CaseErrors, FloatingUnknownChild) {
  expect_floating_error(
      "<floating mkbound=\"1\" rhopbody=\"5\">\n<masss value=\"1\"/>\n</floating>", "<masss",
      "not supported");
}

TEST(CaseErrors, StaggeredLatticeIsNotSupportedYet) {
  test::CaseText t;
  t.constants_extra = "<lattice bound=\"2\" fluid=\"1\"/>";
  expect_error(t.str(), 0, "not supported yet");
}

TEST(CaseErrors, MissingRequiredAttribute) {
  test::CaseText t;
  // pointmin without z
  t.pointmin = R"(x="-1" y="0")";
  const std::string xml = t.str();
  expect_error(xml, line_of(xml, "<pointmin"), "missing attribute 'z'");
}

TEST(CaseErrors, NonNumericValue) {
  test::CaseText t;
  t.dp = "abc";
  const std::string xml = t.str();
  expect_error(xml, line_of(xml, "<definition"), "is not a number");
}

TEST(CaseErrors, NonPositiveDp) {
  test::CaseText t;
  t.dp = "0";
  expect_error(t.str(), 0, "must be positive");
  t.dp = "-0.01";
  expect_error(t.str(), 0, "must be positive");
}

TEST(CaseErrors, PointminAbovePointmax) {
  test::CaseText t;
  t.pointmin = R"(x="5" y="0" z="-1")";
  const std::string xml = t.str();
  expect_error(xml, line_of(xml, "<pointmax"), "is below pointmin x");
}

TEST(CaseErrors, UnknownParameterKeyNamesItsLine) {
  test::CaseText t;
  t.parameters += "\n<parameter key=\"TimeMaxx\" value=\"2\"/>";
  const std::string xml = t.str();
  expect_error(xml, line_of(xml, "TimeMaxx"), "unknown parameter key 'TimeMaxx'");
}

TEST(CaseErrors, ParameterOutOfRange) {
  test::CaseText t;
  t.parameters += "\n<parameter key=\"StepAlgorithm\" value=\"3\"/>";
  expect_error(t.str(), 0, "out of range");
}

TEST(CaseErrors, ShiftingIsRead) {
  test::CaseText t;
  t.parameters += R"(<parameter key="Shifting" value="2"/><parameter key="ShiftCoef" value="-2"/>
                     <parameter key="ShiftTFS" value="1.5"/>)";
  const CaseDef c = read_case(XmlDoc::parse(t.str(), "ok.xml"));
  EXPECT_EQ(c.parameters.shifting, 2);
  EXPECT_EQ(c.parameters.shift_coef, -2);
  EXPECT_EQ(c.parameters.shift_tfs, 1.5);
}

TEST(CaseErrors, ShiftingWithAPositiveCoefficient) {
  test::CaseText t;
  t.parameters += R"(<parameter key="Shifting" value="3"/><parameter key="ShiftCoef" value="2"/>)";
  expect_error(t.str(), 0, "negative coefficient");
}

TEST(CaseErrors, ShiftingThresholdAtTheDimension) {
  test::CaseText t;  // 2D
  t.parameters += R"(<parameter key="Shifting" value="1"/><parameter key="ShiftTFS" value="2"/>)";
  expect_error(t.str(), 0, "not below the dimension (2)");
  test::CaseText u;
  u.parameters += R"(<parameter key="Shifting" value="1"/><parameter key="ShiftTFS" value="-1"/>)";
  expect_error(u.str(), 0, "must be zero or positive");
}

TEST(CaseErrors, ShiftingZeroIsAccepted) {
  test::CaseText t;
  t.parameters +=
      "\n<parameter key=\"Shifting\" value=\"0\"/><parameter key=\"FtPause\" value=\"0\"/>";
  EXPECT_NO_THROW(read_case(XmlDoc::parse(t.str(), "ok.xml")));
}

TEST(CaseErrors, DuplicateParameter) {
  test::CaseText t;
  t.parameters += "\n<parameter key=\"TimeMax\" value=\"2\"/>";
  expect_error(t.str(), 0, "given twice");
}

TEST(CaseErrors, DomainThatWouldShrink) {
  test::CaseText t;
  t.parameters += R"(<simulationdomain><posmin x="default + 0.1"/></simulationdomain>)";
  expect_error(t.str(), 0, "would shrink the domain");
}

TEST(CaseErrors, DomainValueNotUnderstood) {
  test::CaseText t;
  t.parameters += R"(<simulationdomain><posmax x="defualt"/></simulationdomain>)";
  expect_error(t.str(), 0, "is not understood");
}

TEST(CaseErrors, BothCoefhAndHdp) {
  test::CaseText t;
  t.constants_extra = R"(<hdp value="1.5"/>)";
  expect_error(t.str(), 0, "both <coefh> and <hdp>");
}

TEST(CaseErrors, MisspeltAttributeIsReported) {
  test::CaseText t;
  t.constants_extra = "\n<rhopgradient valeu=\"2\"/>";
  const std::string xml = t.str();
  expect_error(xml, line_of(xml, "<rhopgradient"),
               "attribute 'valeu' of <rhopgradient> is not supported");
}

TEST(CaseErrors, CourantNumberAboveOne) {
  test::CaseText t;
  std::string c = t.constants;
  c.replace(c.find(R"(<cflnumber value="0.2"/>)"), 24, R"(<cflnumber value="1.5"/>)");
  t.constants = c;
  expect_error(t.str(), 0, "is above 1");
}

TEST(CaseErrors, BothStopCriteria) {
  test::CaseText t;
  t.parameters +=
      R"(<parameter key="PartsOutMax" value="1"/><parameter key="MinFluidStop" value="0.1"/>)";
  expect_error(t.str(), 0, "keep one");
}

TEST(CaseErrors, NoPenetrationWithoutMdbc) {
  test::CaseText t;
  t.parameters += R"(<parameter key="NoPenetration" value="1"/>)";
  expect_error(t.str(), 0, "set Boundary to 2 or remove NoPenetration");
  t.parameters += R"(<parameter key="Boundary" value="2"/>)";
  EXPECT_NO_THROW(read_case(XmlDoc::parse(t.str(), "case.xml")));
}

TEST(CaseErrors, SlipModeNeedsMdbcAndNotTheNoPenetrationCondition) {
  test::CaseText t;
  t.parameters += R"(<parameter key="SlipMode" value="2"/>)";
  expect_error(t.str(), 0, "set Boundary to 2 (mDBC), or SlipMode to 1 or remove it");
  t.parameters += R"(<parameter key="Boundary" value="2"/>)";
  EXPECT_EQ(read_case(XmlDoc::parse(t.str(), "case.xml")).parameters.slip_mode, 2);
  test::CaseText free = t;
  free.parameters += R"(<parameter key="NoPenetration" value="1"/>)";
  expect_error(free.str(), 0, "use NoPenetration with SlipMode 1, or SlipMode 2 or 3 without it");
  test::CaseText three;
  three.parameters +=
      R"(<parameter key="Boundary" value="2"/><parameter key="SlipMode" value="3"/>)";
  EXPECT_EQ(read_case(XmlDoc::parse(three.str(), "case.xml")).parameters.slip_mode, 3);
  test::CaseText four;
  four.parameters +=
      R"(<parameter key="Boundary" value="2"/><parameter key="SlipMode" value="4"/>)";
  EXPECT_THROW(read_case(XmlDoc::parse(four.str(), "case.xml")), InputError);
}

TEST(CaseErrors, WrongRootElement) {
  expect_error("<cases><casedef/></cases>", 1, "root element must be <case>");
}

TEST(CaseErrors, MissingFileIsAnIoError) {
  EXPECT_THROW(read_case_file("/nonexistent/dir/case_Def.xml"), IoError);
}

}  // namespace
}  // namespace sph
