// The part files of a run directory and the --first/--last window.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/part_names.hpp"
#include "partvtk/part_series.hpp"
#include "partvtk_fixture.hpp"

namespace sph::partvtk {
namespace {

using test::PartvtkTest;
namespace fs = std::filesystem;

template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(PartIndex, TheSolversNamesOnly) {
  EXPECT_EQ(part_index("part_0000.h5"), 0);
  EXPECT_EQ(part_index("part_0042.h5"), 42);
  EXPECT_EQ(part_index("part_10000.h5"), 10000);
  EXPECT_FALSE(part_index("part_042.h5"));
  EXPECT_FALSE(part_index("part_00042.h5"));
  EXPECT_FALSE(part_index("part_0042.h5.tmp12"));
  EXPECT_FALSE(part_index(".part_0042.h5.tmp12"));
  EXPECT_FALSE(part_index("part_00a2.h5"));
  EXPECT_FALSE(part_index("excluded.h5"));
}

using PartSeries = PartvtkTest;

TEST_F(PartSeries, ListsFloatingSeriesByMkAndIgnoresOtherFiles) {
  EXPECT_TRUE(floating_series_files(rundir()).empty());  // no floating/ at all
  fs::create_directories(fs::path(rundir()) / "floating");
  for (const char* name :
       {"mk60.csv", "mk7.csv", "mk060.csv", "mk61.csv.tmp3", "mkx.csv", "mk.csv", "body.csv"})
    std::ofstream(fs::path(rundir()) / "floating" / name) << "x";
  const auto files = floating_series_files(rundir());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].first, 7);
  EXPECT_EQ(fs::path(files[0].second).filename(), "mk7.csv");
  EXPECT_EQ(files[1].first, 60);
  EXPECT_EQ(floating_series_name(60), "floating/mk60.csv");
}

TEST_F(PartSeries, ListsPartsByIndexAndIgnoresOtherFiles) {
  for (const char* name : {"part_0010.h5", "part_0002.h5", "part_10000.h5", "excluded.h5",
                           ".part_0003.h5.tmp99", "part_003.h5"})
    std::ofstream(fs::path(rundir()) / "parts" / name) << "x";
  const std::vector<PartFile> parts = list_parts(rundir());
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].index, 2);
  EXPECT_EQ(parts[0].stem, "part_0002");
  EXPECT_EQ(parts[1].index, 10);
  EXPECT_EQ(parts[2].index, 10000);
  EXPECT_EQ(parts[2].stem, "part_10000");
  EXPECT_EQ(parts[2].path, (fs::path(rundir()) / "parts" / "part_10000.h5").string());

  EXPECT_EQ(select_parts(parts, 3, std::nullopt).size(), 2u);
  EXPECT_EQ(select_parts(parts, std::nullopt, 10).size(), 2u);
  EXPECT_EQ(select_parts(parts, 10, 10).size(), 1u);
  const std::string m = input_error([&] { select_parts(parts, 11, 9999); });
  EXPECT_NE(m.find("--first 11 --last 9999"), std::string::npos) << m;
  EXPECT_NE(m.find("selects no part"), std::string::npos) << m;
  EXPECT_NE(m.find("parts 2 to 10000 (3 files)"), std::string::npos) << m;
  const std::string backwards = input_error([&] { select_parts(parts, 5, 4); });
  EXPECT_NE(backwards.find("--first 5 --last 4"), std::string::npos) << backwards;
  EXPECT_NE(backwards.find("after the last"), std::string::npos) << backwards;
}

TEST_F(PartSeries, MissingRunDirectoryOrPartsSayWhatToRun) {
  const std::string missing = rundir() + "/nowhere";
  std::string m = input_error([&] { list_parts(missing); });
  EXPECT_NE(m.find(missing + ": the run directory does not exist"), std::string::npos) << m;
  std::ofstream(fs::path(rundir()) / "case.xml") << "x";
  m = input_error([&] { list_parts(rundir() + "/case.xml"); });
  EXPECT_NE(m.find("is not a directory"), std::string::npos) << m;
  m = input_error([&] { list_parts(rundir()); });
  EXPECT_NE(m.find("holds no part file"), std::string::npos) << m;
  EXPECT_NE(m.find("run the solver"), std::string::npos) << m;
  fs::remove_all(fs::path(rundir()) / "parts");
  m = input_error([&] { list_parts(rundir()); });
  EXPECT_NE(m.find("has no parts/ folder"), std::string::npos) << m;
  EXPECT_NE(m.find("run the solver"), std::string::npos) << m;
}

}  // namespace
}  // namespace sph::partvtk
