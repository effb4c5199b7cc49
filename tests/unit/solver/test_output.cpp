// The solver's output: part files and the parts.xdmf index (restart, forget_from),
// parts/excluded.h5, the checkpoint round trip and its errors, run.log, run.json and the
// progress line.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/particle_file.hpp"
#include "solver/output/excluded.hpp"
#include "solver/output/excluded_io.hpp"
#include "solver/output/run_output.hpp"
#include "solver/output/run_report.hpp"

namespace sph::solver {
namespace {

namespace fs = std::filesystem;

// ---- fixtures and helpers

/// Each test gets an empty run directory, private to this process, removed after a pass.
class OutputTest : public ::testing::Test {
 public:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ =
        fs::temp_directory_path() / ("breakwater_test_output_" + std::to_string(::getpid())) / name;
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "an HDF5 object was left open";
    if (HasFailure()) return;  // keep the files to look at
    fs::remove_all(dir_);
    std::error_code ec;
    fs::remove(dir_.parent_path(), ec);  // the process's folder, once empty
  }
  std::string rundir() const { return dir_.string(); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// File names in `sub` (sorted), hidden temporaries included.
  std::vector<std::string> listing(const std::string& sub = ".") const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_ / sub)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

ParticleFileHeader base_header() {
  ParticleFileHeader h;
  h.dim = 3;
  h.dp = 0.01;
  h.h = 0.0173205;
  h.kernel = "wendland";
  h.rho0 = 1000;
  h.cs = 30.5;
  h.gamma = 7;
  h.b = 132889.28;
  h.mass_bound = 0.001;
  h.mass_fluid = 0.001;
  return h;
}

/// `owned` particles in shuffled id order (ids with gaps, starting at `first_id`) followed by
/// `halo` rows that must never be written; random finite values needing full precision.
ParticleState random_state(std::size_t owned, std::size_t halo, unsigned seed,
                           bool pos_prev = false, bool vel_prev = false, bool rho_prev = false,
                           std::uint64_t first_id = 0) {
  std::mt19937_64 rng(seed);
  const std::size_t n = owned + halo;
  std::vector<std::uint64_t> ids(n);
  std::uint64_t id = first_id;
  for (auto& v : ids) v = (id += 1 + rng() % 4);
  std::shuffle(ids.begin(), ids.end(), rng);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  ParticleState s;
  s.owned = owned;
  for (std::size_t k = 0; k < n; ++k) {
    s.id.push_back(ids[k]);
    s.type.push_back(static_cast<std::uint8_t>(rng() % 4));
    s.mk.push_back(static_cast<std::uint16_t>(rng() % 65536));
    for (int c = 0; c < 3; ++c) s.pos.push_back(coord(rng));
    for (int c = 0; c < 3; ++c) s.vel.push_back(unit(rng) * 4.0f);
    s.rho.push_back(1000.0f + unit(rng));
    if (pos_prev)
      for (int c = 0; c < 3; ++c) s.pos_prev.push_back(coord(rng));
    if (vel_prev)
      for (int c = 0; c < 3; ++c) s.vel_prev.push_back(unit(rng));
    if (rho_prev) s.rho_prev.push_back(999.0f + unit(rng));
  }
  return s;
}

/// The owned rows of `s` in id order, with the history arrays that are allocated.
ParticleState owned_in_id_order(const ParticleState& s) {
  std::vector<std::size_t> order(s.owned);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  ParticleState o;
  o.owned = s.owned;
  for (std::size_t r : order) {
    o.id.push_back(s.id[r]);
    o.type.push_back(s.type[r]);
    o.mk.push_back(s.mk[r]);
    o.rho.push_back(s.rho[r]);
    if (!s.rho_prev.empty()) o.rho_prev.push_back(s.rho_prev[r]);
    for (int c = 0; c < 3; ++c) {
      o.pos.push_back(s.pos[3 * r + c]);
      o.vel.push_back(s.vel[3 * r + c]);
      if (!s.pos_prev.empty()) o.pos_prev.push_back(s.pos_prev[3 * r + c]);
      if (!s.vel_prev.empty()) o.vel_prev.push_back(s.vel_prev[3 * r + c]);
    }
  }
  return o;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_state(const ParticleState& got, const ParticleState& want) {
  EXPECT_EQ(got.owned, want.owned);
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.type, want.type);
  EXPECT_EQ(got.mk, want.mk);
  EXPECT_TRUE(same_bits(got.pos, want.pos)) << "pos";
  EXPECT_TRUE(same_bits(got.vel, want.vel)) << "vel";
  EXPECT_TRUE(same_bits(got.rho, want.rho)) << "rho";
  EXPECT_TRUE(same_bits(got.pos_prev, want.pos_prev)) << "pos_prev";
  EXPECT_TRUE(same_bits(got.vel_prev, want.vel_prev)) << "vel_prev";
  EXPECT_TRUE(same_bits(got.rho_prev, want.rho_prev)) << "rho_prev";
}

std::vector<ExcludedParticle> sample_excluded() {
  std::vector<ExcludedParticle> v(3);
  const ExclusionReason reasons[] = {ExclusionReason::kOutOfDomain, ExclusionReason::kDensityHigh,
                                     ExclusionReason::kNotFinite};
  for (int k = 0; k < 3; ++k) {
    ExcludedParticle& e = v[k];
    e.id = k == 2 ? (std::uint64_t{1} << 40) + 7 : 17u * (k + 1);
    e.type = 3;
    e.mk = static_cast<std::uint16_t>(65535 - k);
    for (int c = 0; c < 3; ++c) {
      e.pos[c] = 0.1 * (k + 1) + c / 3.0;
      e.vel[c] = static_cast<float>(-1.0 / 7 * (c + 1));
    }
    e.rho = 1000.0f + static_cast<float>(k) / 3.0f;
    e.time = 0.123456789012345 * (k + 1);
    e.step = 1234567890123 + k;
    e.reason = reasons[k];
  }
  v[2].rho = std::numeric_limits<float>::quiet_NaN();  // why it was excluded
  return v;
}

void expect_same_excluded(const std::vector<ExcludedParticle>& got,
                          const std::vector<ExcludedParticle>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].id, want[k].id);
    EXPECT_EQ(got[k].type, want[k].type);
    EXPECT_EQ(got[k].mk, want[k].mk);
    EXPECT_EQ(std::memcmp(got[k].pos, want[k].pos, sizeof got[k].pos), 0);
    EXPECT_EQ(std::memcmp(got[k].vel, want[k].vel, sizeof got[k].vel), 0);
    EXPECT_EQ(std::memcmp(&got[k].rho, &want[k].rho, sizeof(float)), 0);
    EXPECT_EQ(got[k].time, want[k].time);
    EXPECT_EQ(got[k].step, want[k].step);
    EXPECT_EQ(got[k].reason, want[k].reason);
  }
}

std::string file_text(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// HDF5 class, signedness and size of a dataset's stored type, and its shape.
struct StoredDataset {
  H5T_class_t cls = H5T_NO_CLASS;
  bool is_unsigned = false;
  std::size_t size = 0;
  std::vector<hsize_t> dims;
};

StoredDataset stored(const std::string& file_path, const std::string& name) {
  StoredDataset d;
  const hid_t file = H5Fopen(file_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return d;
  const hid_t dset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (dset >= 0) {
    const hid_t type = H5Dget_type(dset), space = H5Dget_space(dset);
    d.cls = H5Tget_class(type);
    d.is_unsigned = d.cls == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_NONE;
    d.size = H5Tget_size(type);
    d.dims.resize(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, d.dims.data(), nullptr);
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(dset);
  }
  H5Fclose(file);
  return d;
}

bool has_link(const std::string& file_path, const char* name) {
  const hid_t file = H5Fopen(file_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool yes = H5Lexists(file, name, H5P_DEFAULT) > 0;
  H5Fclose(file);
  return yes;
}

/// Runs `body` and returns the IoError message it throws ("" when none).
template <class F>
std::string io_error_of(F&& body) {
  try {
    body();
  } catch (const IoError& e) {
    return e.what();
  }
  return {};
}

// ---- exclusion reasons

TEST(ExclusionReason, NamesAreTheDocumentedOnes) {
  EXPECT_STREQ(exclusion_reason_name(ExclusionReason::kOutOfDomain), "out of domain");
  EXPECT_STREQ(exclusion_reason_name(ExclusionReason::kDensityLow), "density below RhopOutMin");
  EXPECT_STREQ(exclusion_reason_name(ExclusionReason::kDensityHigh), "density above RhopOutMax");
  EXPECT_STREQ(exclusion_reason_name(ExclusionReason::kNotFinite), "not finite");
}

// ---- part files

TEST_F(OutputTest, PartHoldsTheOwnedRowsInIdOrderWithTimeStepAndCounts) {
  const ParticleState s = random_state(300, 40, 1);
  PartWriter writer(rundir(), base_header());
  writer.write(0, 0.25, 1234, s);

  ParticleFileHeader h;
  const ParticleArrays got = read_particle_file(path("parts/part_0000.h5"), &h);
  const ParticleState want = owned_in_id_order(s);
  EXPECT_EQ(h.time, 0.25);
  EXPECT_EQ(h.step, 1234);
  EXPECT_EQ(h.kernel, "wendland");
  EXPECT_EQ(h.b, base_header().b);
  std::array<std::uint64_t, 4> counts{};
  for (std::size_t k = 0; k < s.owned; ++k) ++counts[s.type[k]];
  EXPECT_EQ(h.counts, counts);
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.type, want.type);
  EXPECT_EQ(got.mk, want.mk);
  EXPECT_TRUE(same_bits(got.pos, want.pos));
  EXPECT_TRUE(same_bits(got.vel, want.vel));
  EXPECT_TRUE(same_bits(got.rho, want.rho));
  EXPECT_EQ(listing("parts"), std::vector<std::string>{"part_0000.h5"});  // no temporary
  EXPECT_EQ(listing(), (std::vector<std::string>{"parts", "parts.xdmf"}));
}

TEST_F(OutputTest, PartNamesHaveFourDigitsAndMorePast9999) {
  const ParticleState s = random_state(5, 0, 2);
  PartWriter writer(rundir(), base_header());
  writer.write(7, 0.1, 1, s);
  writer.write(9999, 0.2, 2, s);
  writer.write(12345, 0.3, 3, s);
  EXPECT_EQ(listing("parts"),
            (std::vector<std::string>{"part_0007.h5", "part_12345.h5", "part_9999.h5"}));
}

/// One grid of parts.xdmf as the test reads it back.
struct XdmfGrid {
  std::string name;
  double time = -1;
  std::uint64_t count = 0;
  std::map<std::string, const tinyxml2::XMLElement*> items;  ///< "geometry", "vel", ...
};

/// Parses RUNDIR/parts.xdmf and checks the structure every grid shares; returns the grids.
std::vector<XdmfGrid> read_xdmf(tinyxml2::XMLDocument& doc, const std::string& file) {
  std::vector<XdmfGrid> grids;
  EXPECT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) return grids;
  EXPECT_STREQ(root->Name(), "Xdmf");
  EXPECT_STREQ(root->Attribute("Version"), "3.0");
  const tinyxml2::XMLElement* collection =
      root->FirstChildElement("Domain")
          ? root->FirstChildElement("Domain")->FirstChildElement("Grid")
          : nullptr;
  if (collection == nullptr) {
    ADD_FAILURE() << "no Domain/Grid";
    return grids;
  }
  EXPECT_STREQ(collection->Attribute("GridType"), "Collection");
  EXPECT_STREQ(collection->Attribute("CollectionType"), "Temporal");
  for (const auto* g = collection->FirstChildElement("Grid"); g;
       g = g->NextSiblingElement("Grid")) {
    XdmfGrid grid;
    grid.name = g->Attribute("Name") ? g->Attribute("Name") : "";
    EXPECT_STREQ(g->Attribute("GridType"), "Uniform");
    const auto* time = g->FirstChildElement("Time");
    EXPECT_NE(time, nullptr);
    if (time && time->Attribute("Value"))
      grid.time = std::strtod(time->Attribute("Value"), nullptr);
    const auto* topology = g->FirstChildElement("Topology");
    EXPECT_NE(topology, nullptr);
    if (topology) {
      EXPECT_STREQ(topology->Attribute("TopologyType"), "Polyvertex");
      grid.count = std::strtoull(topology->Attribute("NumberOfElements"), nullptr, 10);
    }
    const auto* geometry = g->FirstChildElement("Geometry");
    EXPECT_NE(geometry, nullptr);
    if (geometry) {
      EXPECT_STREQ(geometry->Attribute("GeometryType"), "XYZ");
      grid.items["geometry"] = geometry->FirstChildElement("DataItem");
    }
    for (const auto* a = g->FirstChildElement("Attribute"); a;
         a = a->NextSiblingElement("Attribute")) {
      EXPECT_STREQ(a->Attribute("Center"), "Node");
      const std::string name = a->Attribute("Name");
      EXPECT_STREQ(a->Attribute("AttributeType"), name == "vel" ? "Vector" : "Scalar") << name;
      grid.items[name] = a->FirstChildElement("DataItem");
    }
    grids.push_back(grid);
  }
  return grids;
}

/// Checks a DataItem: HDF reference `parts/FILE:/DATASET` to an existing dataset of the shape
/// and number type announced; returns "FILE:/DATASET".
std::string check_data_item(const tinyxml2::XMLElement* item, const std::string& rundir,
                            const std::string& dims, const char* number_type, int precision) {
  if (item == nullptr) {
    ADD_FAILURE() << "missing DataItem";
    return {};
  }
  EXPECT_STREQ(item->Attribute("Format"), "HDF");
  EXPECT_EQ(std::string(item->Attribute("Dimensions")), dims);
  EXPECT_STREQ(item->Attribute("NumberType"), number_type);
  EXPECT_EQ(item->IntAttribute("Precision"), precision);
  const std::string ref = item->GetText() ? item->GetText() : "";
  const std::size_t colon = ref.find(":/");
  if (colon == std::string::npos) {
    ADD_FAILURE() << "not an HDF reference: " << ref;
    return ref;
  }
  const std::string file = rundir + "/" + ref.substr(0, colon);
  const StoredDataset d = stored(file, ref.substr(colon + 1));
  std::string shape;
  for (hsize_t v : d.dims) shape += (shape.empty() ? "" : " ") + std::to_string(v);
  EXPECT_EQ(shape, dims) << ref;
  const std::string type = number_type;
  EXPECT_EQ(d.cls, type == "Float" ? H5T_FLOAT : H5T_INTEGER) << ref;
  if (type == "Int") {
    EXPECT_EQ(d.size, 8u) << ref;  // uint64 ids, announced as Int 8 (values below 2^63)
  } else {
    EXPECT_EQ(d.size, static_cast<std::size_t>(precision)) << ref;
    if (type != "Float") {
      EXPECT_TRUE(d.is_unsigned) << ref;
    }
  }
  return ref.substr(ref.find('/') + 1);
}

TEST_F(OutputTest, XdmfListsEveryPartWithItsFileTimeAndCount) {
  PartWriter writer(rundir(), base_header());
  const double times[] = {0.0, 0.1, 0.30000000000000004};
  const std::size_t counts[] = {50, 61, 7};
  for (int k = 0; k < 3; ++k) writer.write(k, times[k], 10 * k, random_state(counts[k], 3, 10 + k));

  tinyxml2::XMLDocument doc;
  const std::vector<XdmfGrid> grids = read_xdmf(doc, path("parts.xdmf"));
  ASSERT_EQ(grids.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const XdmfGrid& g = grids[k];
    const std::string part = "part_000" + std::to_string(k);
    const std::string n = std::to_string(counts[k]);
    EXPECT_EQ(g.name, part);
    EXPECT_EQ(g.time, times[k]);  // exact: the text reads back as the same double
    EXPECT_EQ(g.count, counts[k]);
    EXPECT_EQ(g.items.size(), 6u);
    EXPECT_EQ(check_data_item(g.items.at("geometry"), rundir(), n + " 3", "Float", 8),
              part + ".h5:/pos");
    EXPECT_EQ(check_data_item(g.items.at("vel"), rundir(), n + " 3", "Float", 4),
              part + ".h5:/vel");
    EXPECT_EQ(check_data_item(g.items.at("rho"), rundir(), n, "Float", 4), part + ".h5:/rho");
    EXPECT_EQ(check_data_item(g.items.at("id"), rundir(), n, "UInt", 4), part + ".h5:/id");
    EXPECT_EQ(check_data_item(g.items.at("type"), rundir(), n, "UChar", 1), part + ".h5:/type");
    EXPECT_EQ(check_data_item(g.items.at("mk"), rundir(), n, "UShort", 2), part + ".h5:/mk");
  }
}

TEST_F(OutputTest, XdmfAnnouncesWideIdsAsInt8) {
  PartWriter writer(rundir(), base_header());
  writer.write(0, 0.0, 0, random_state(4, 0, 3, false, false, false, std::uint64_t{1} << 33));
  tinyxml2::XMLDocument doc;
  const std::vector<XdmfGrid> grids = read_xdmf(doc, path("parts.xdmf"));
  ASSERT_EQ(grids.size(), 1u);
  check_data_item(grids[0].items.at("id"), rundir(), "4", "Int", 8);
}

TEST_F(OutputTest, RestartedWriterKeepsTheEarlierPartsInTheIndex) {
  {
    PartWriter first(rundir(), base_header());
    for (int k = 0; k < 3; ++k) first.write(k, 0.5 * k, k, random_state(10 + k, 0, 20 + k));
  }
  PartWriter again(rundir(), base_header());
  EXPECT_TRUE(again.unreadable_parts().empty());
  again.write(3, 1.5, 3, random_state(20, 0, 30));
  tinyxml2::XMLDocument doc;
  const std::vector<XdmfGrid> grids = read_xdmf(doc, path("parts.xdmf"));
  ASSERT_EQ(grids.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(grids[k].name, "part_000" + std::to_string(k));
    EXPECT_EQ(grids[k].time, 0.5 * k);
    EXPECT_EQ(grids[k].count, k < 3 ? 10u + k : 20u);
  }
}

TEST_F(OutputTest, ForgetFromDeletesLaterPartsAndDropsThemFromTheIndex) {
  {
    PartWriter first(rundir(), base_header());
    for (int k = 0; k < 4; ++k) first.write(k, 0.1 * k, k, random_state(5, 0, 40 + k));
  }
  std::ofstream(path("parts/part_0005.h5")) << "not an HDF5 file";  // e.g. damaged by hand
  PartWriter writer(rundir(), base_header());
  ASSERT_EQ(writer.unreadable_parts().size(), 1u);
  EXPECT_NE(writer.unreadable_parts()[0].find("part_0005.h5"), std::string::npos);
  writer.forget_from(2);
  EXPECT_EQ(listing("parts"), (std::vector<std::string>{"part_0000.h5", "part_0001.h5"}));
  EXPECT_TRUE(writer.unreadable_parts().empty());
  {
    tinyxml2::XMLDocument doc;
    const std::vector<XdmfGrid> grids = read_xdmf(doc, path("parts.xdmf"));
    ASSERT_EQ(grids.size(), 2u);
    EXPECT_EQ(grids[1].name, "part_0001");
  }
  writer.write(2, 0.25, 2, random_state(8, 0, 50));  // the restarted run goes on
  {
    tinyxml2::XMLDocument doc;
    const std::vector<XdmfGrid> grids = read_xdmf(doc, path("parts.xdmf"));
    ASSERT_EQ(grids.size(), 3u);
    EXPECT_EQ(grids[2].time, 0.25);
    EXPECT_EQ(grids[2].count, 8u);
  }
  writer.forget_from(0);
  EXPECT_TRUE(listing("parts").empty());
  EXPECT_FALSE(fs::exists(path("parts.xdmf")));
}

TEST_F(OutputTest, FailedPartLeavesTheIndexAndNoFileBehind) {
  PartWriter writer(rundir(), base_header());
  writer.write(0, 0.0, 0, random_state(5, 0, 60));
  const std::string xdmf_before = file_text(path("parts.xdmf"));
  ParticleState bad = random_state(5, 0, 61);
  bad.type[2] = 9;
  const std::string message = io_error_of([&] { writer.write(1, 0.1, 1, bad); });
  EXPECT_NE(message.find("part_0001.h5"), std::string::npos) << message;
  EXPECT_EQ(listing("parts"), std::vector<std::string>{"part_0000.h5"});
  EXPECT_EQ(file_text(path("parts.xdmf")), xdmf_before);
}

// ---- parts/excluded.h5

TEST_F(OutputTest, ExcludedFileStoresEveryFieldWithTheDocumentedTypes) {
  PartWriter writer(rundir(), base_header());
  const std::vector<ExcludedParticle> excluded = sample_excluded();
  writer.write_excluded(excluded);
  const std::string file = path("parts/excluded.h5");
  EXPECT_EQ(listing("parts"), std::vector<std::string>{"excluded.h5"});
  struct Want {
    const char* name;
    H5T_class_t cls;
    bool is_unsigned;
    std::size_t size;
    int cols;
  };
  const Want wants[] = {{"id", H5T_INTEGER, true, 8, 1},    {"type", H5T_INTEGER, true, 1, 1},
                        {"mk", H5T_INTEGER, true, 2, 1},    {"pos", H5T_FLOAT, false, 8, 3},
                        {"vel", H5T_FLOAT, false, 4, 3},    {"rho", H5T_FLOAT, false, 4, 1},
                        {"time", H5T_FLOAT, false, 8, 1},   {"step", H5T_INTEGER, false, 8, 1},
                        {"reason", H5T_INTEGER, true, 1, 1}};
  for (const Want& w : wants) {
    const StoredDataset d = stored(file, w.name);
    EXPECT_EQ(d.cls, w.cls) << w.name;
    EXPECT_EQ(d.is_unsigned, w.is_unsigned) << w.name;
    EXPECT_EQ(d.size, w.size) << w.name;
    const std::vector<hsize_t> shape =
        w.cols == 1 ? std::vector<hsize_t>{3} : std::vector<hsize_t>{3, 3};
    EXPECT_EQ(d.dims, shape) << w.name;
  }
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  expect_same_excluded(read_excluded_table(f), excluded);
  EXPECT_EQ(
      exclusion_reason_legend(),
      "1 out of domain; 2 density below RhopOutMin; 3 density above RhopOutMax; 4 not finite");
  const hid_t attr = H5Aopen(f, "reasons", H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  std::string text(H5Tget_size(type), '\0');
  H5Aread(attr, type, text.data());
  EXPECT_EQ(text, exclusion_reason_legend());
  H5Tclose(type);
  H5Aclose(attr);
  H5Fclose(f);
}

TEST_F(OutputTest, ExcludedFileMayHoldNoRowsAndIsReplacedWhole) {
  PartWriter writer(rundir(), base_header());
  writer.write_excluded(sample_excluded());
  writer.write_excluded({});
  const std::string file = path("parts/excluded.h5");
  EXPECT_EQ(stored(file, "id").dims, std::vector<hsize_t>{0});
  EXPECT_EQ(stored(file, "pos").dims, (std::vector<hsize_t>{0, 3}));
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_TRUE(read_excluded_table(f).empty());
  H5Fclose(f);
  EXPECT_EQ(listing("parts"), std::vector<std::string>{"excluded.h5"});
}

// ---- checkpoint

Checkpoint sample_checkpoint(ParticleState state) {
  Checkpoint c;
  c.time = 0.7071067811865476;
  c.step = 98765432123;
  c.next_part = 42;
  c.next_output_time = 0.75000000000000011;
  c.verlet_counter = 37;
  c.dt_previous = 1.2345678901234567e-5;
  c.dt_clamped = (std::uint64_t{1} << 50) + 3;
  c.state = std::move(state);
  c.excluded = sample_excluded();
  return c;
}

struct History {
  bool pos_prev, vel_prev, rho_prev;
};

class CheckpointHistory : public OutputTest, public ::testing::WithParamInterface<History> {};

TEST_P(CheckpointHistory, RoundTripRestoresEveryBitAndOnlyTheHistoryWritten) {
  const History hist = GetParam();
  Checkpoint c =
      sample_checkpoint(random_state(500, 60, 7, hist.pos_prev, hist.vel_prev, hist.rho_prev));
  write_checkpoint(rundir(), base_header(), c);
  EXPECT_EQ(listing(), std::vector<std::string>{"checkpoint.h5"});
  const std::string file = path("checkpoint.h5");
  EXPECT_EQ(has_link(file, "pos_prev"), hist.pos_prev);
  EXPECT_EQ(has_link(file, "vel_prev"), hist.vel_prev);
  EXPECT_EQ(has_link(file, "rho_prev"), hist.rho_prev);

  ParticleFileHeader header;
  const Checkpoint got = read_checkpoint(rundir(), &header);
  EXPECT_EQ(got.time, c.time);
  EXPECT_EQ(got.step, c.step);
  EXPECT_EQ(got.next_part, c.next_part);
  EXPECT_EQ(got.next_output_time, c.next_output_time);
  EXPECT_EQ(got.verlet_counter, c.verlet_counter);
  EXPECT_EQ(got.dt_previous, c.dt_previous);
  EXPECT_EQ(got.dt_clamped, c.dt_clamped);
  expect_same_state(got.state, owned_in_id_order(c.state));
  expect_same_excluded(got.excluded, c.excluded);
  EXPECT_EQ(header.time, c.time);
  EXPECT_EQ(header.mass_fluid, base_header().mass_fluid);
}

TEST_F(OutputTest, CheckpointOfAStateInIdOrderWritesItInPlaceAndLeavesItAsItWas) {
  // The solver's path: rows already in id order are lent to the writer (no copy) and come
  // back; the halo rows are dropped, never written.
  ParticleState s = random_state(400, 30, 21, true, true, true);
  s.put_in_id_order(s.id.empty() ? 0 : *std::max_element(s.id.begin(), s.id.end()) + 1);
  const ParticleState before = s;
  Checkpoint c = sample_checkpoint(std::move(s));
  write_checkpoint(rundir(), base_header(), c);
  expect_same_state(c.state, before);
  const Checkpoint got = read_checkpoint(rundir());
  expect_same_state(got.state, before);
}

TEST(ParticleStateOrder, PutInIdOrderSortsEveryArrayByIdAndDropsTheHalo) {
  ParticleState s = random_state(300, 25, 22, true, true, true);
  const ParticleState want = owned_in_id_order(s);
  s.put_in_id_order(s.id.empty() ? 0 : *std::max_element(s.id.begin(), s.id.end()) + 1);
  EXPECT_EQ(s.size(), s.owned);
  expect_same_state(s, want);
}

TEST(ParticleStateOrder, PutInIdOrderRefusesAnIdBeyondTheBoundAndATwiceHeldId) {
  ParticleState s = random_state(50, 0, 23);
  const std::uint64_t top = *std::max_element(s.id.begin(), s.id.end());
  try {
    s.put_in_id_order(top);
    FAIL() << "an id equal to the bound was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not below the run's id bound"), std::string::npos)
        << e.what();
  }
  ParticleState twice = random_state(50, 0, 24);
  twice.id[7] = twice.id[3];
  try {
    twice.put_in_id_order(top + 1000);
    FAIL() << "an id held twice was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("held twice"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, CheckpointHistory,
                         ::testing::Values(History{false, false, false},  // no history
                                           History{false, true, false},   // Verlet
                                           History{true, true, true},     // Symplectic
                                           History{true, false, true}));

TEST_F(OutputTest, CheckpointHoldsThePartFileDatasetsAndTheDocumentedAttributes) {
  Checkpoint c = sample_checkpoint(random_state(120, 0, 8));
  write_checkpoint(rundir(), base_header(), c);
  PartWriter writer(rundir(), base_header());
  writer.write(0, c.time, c.step, c.state);
  ParticleFileHeader hc, hp;
  const ParticleArrays from_checkpoint = read_particle_file(path("checkpoint.h5"), &hc);
  const ParticleArrays from_part = read_particle_file(path("parts/part_0000.h5"), &hp);
  EXPECT_EQ(hc.counts, hp.counts);
  EXPECT_EQ(hc.step, c.step);
  EXPECT_EQ(from_checkpoint.id, from_part.id);
  EXPECT_TRUE(same_bits(from_checkpoint.pos, from_part.pos));
  EXPECT_TRUE(same_bits(from_checkpoint.vel, from_part.vel));
  EXPECT_TRUE(same_bits(from_checkpoint.rho, from_part.rho));

  const hid_t f = H5Fopen(path("checkpoint.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* name : {"time", "step", "next_part", "next_output_time", "verlet_counter",
                           "dt_previous", "dt_clamped", "checkpoint_version"})
    EXPECT_GT(H5Aexists(f, name), 0) << name;
  int version = 0;
  const hid_t attr = H5Aopen(f, "checkpoint_version", H5P_DEFAULT);
  H5Aread(attr, H5T_NATIVE_INT, &version);
  H5Aclose(attr);
  EXPECT_EQ(version, 1);
  EXPECT_GT(H5Lexists(f, "excluded", H5P_DEFAULT), 0);
  H5Fclose(f);
  EXPECT_EQ(stored(path("checkpoint.h5"), "excluded/pos").dims, (std::vector<hsize_t>{3, 3}));
}

TEST_F(OutputTest, MissingCheckpointIsAnIoErrorNamingTheFile) {
  const std::string message = io_error_of([&] { read_checkpoint(rundir()); });
  EXPECT_NE(message.find(path("checkpoint.h5")), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(OutputTest, CorruptCheckpointIsAnIoErrorNamingTheFile) {
  std::ofstream(path("checkpoint.h5")) << "garbage, not HDF5";
  std::string message = io_error_of([&] { read_checkpoint(rundir()); });
  EXPECT_NE(message.find(path("checkpoint.h5")), std::string::npos) << message;

  // A particle file that is not a checkpoint (a part copied over it).
  PartWriter writer(rundir(), base_header());
  writer.write(0, 0.0, 0, random_state(4, 0, 9));
  fs::copy_file(path("parts/part_0000.h5"), path("checkpoint.h5"),
                fs::copy_options::overwrite_existing);
  message = io_error_of([&] { read_checkpoint(rundir()); });
  EXPECT_NE(message.find(path("checkpoint.h5")), std::string::npos) << message;
  EXPECT_NE(message.find("not a checkpoint"), std::string::npos) << message;

  // A history dataset with the wrong number of rows.
  write_checkpoint(rundir(), base_header(), sample_checkpoint(random_state(10, 0, 11, true)));
  const hid_t f = H5Fopen(path("checkpoint.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "pos_prev", H5P_DEFAULT);
  const hsize_t dims[2] = {9, 3};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t d =
      H5Dcreate2(f, "pos_prev", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dclose(d);
  H5Sclose(space);
  H5Fclose(f);
  message = io_error_of([&] { read_checkpoint(rundir()); });
  EXPECT_NE(message.find("pos_prev"), std::string::npos) << message;
  EXPECT_NE(message.find("9 rows, expected 10"), std::string::npos) << message;
}

TEST_F(OutputTest, FailedCheckpointLeavesThePreviousOneUntouched) {
  write_checkpoint(rundir(), base_header(), sample_checkpoint(random_state(10, 0, 12)));
  const std::string before = file_text(path("checkpoint.h5"));
  ParticleState short_history = random_state(10, 0, 13, true);
  short_history.pos_prev.resize(6);
  std::string message = io_error_of(
      [&] { write_checkpoint(rundir(), base_header(), sample_checkpoint(short_history)); });
  EXPECT_NE(message.find("pos_prev"), std::string::npos) << message;
  ParticleState bad_type = random_state(10, 0, 14);
  bad_type.type[0] = 4;
  message =
      io_error_of([&] { write_checkpoint(rundir(), base_header(), sample_checkpoint(bad_type)); });
  EXPECT_NE(message.find(path("checkpoint.h5")), std::string::npos) << message;
  EXPECT_EQ(file_text(path("checkpoint.h5")), before);
  EXPECT_EQ(listing(), std::vector<std::string>{"checkpoint.h5"});
}

// ---- run.log

TEST_F(OutputTest, LogLinesAreTimestampedFlushedAndEchoedUnlessQuiet) {
  ::testing::internal::CaptureStdout();
  {
    RunLog log(rundir(), false, false);
    log.line("first");
    log.line("two\nlines");
    const std::string text = file_text(path("run.log"));  // flushed while still open
    const std::regex stamped(R"(\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2} first\n)"
                             R"(\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2} two\n)"
                             R"(\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2} lines\n)");
    EXPECT_TRUE(std::regex_match(text, stamped)) << text;
  }
  {
    RunLog quiet(rundir(), true, true);
    quiet.line("appended");
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "first\ntwo\nlines\n");
  const std::string text = file_text(path("run.log"));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);
  EXPECT_NE(text.find(" appended\n"), std::string::npos);
  {
    RunLog fresh(rundir(), false, true);  // truncates
    fresh.line("new run");
  }
  const std::string fresh_text = file_text(path("run.log"));
  EXPECT_EQ(std::count(fresh_text.begin(), fresh_text.end(), '\n'), 1);
  EXPECT_NE(fresh_text.find(" new run\n"), std::string::npos);
}

TEST_F(OutputTest, LogInAMissingDirectoryIsAnIoError) {
  const std::string message = io_error_of([&] { RunLog log(path("no/such/dir"), false, true); });
  EXPECT_NE(message.find("run.log"), std::string::npos) << message;
}

// ---- run.json

/// A minimal JSON reader for what run.json may hold: objects, strings, numbers, null.
struct Json {
  enum Kind { kNull, kNumber, kString, kObject, kArray } kind = kNull;
  std::string text;  ///< string value, or the number as written
  std::map<std::string, Json> members;
  std::vector<Json> items;         ///< array elements
  std::vector<std::string> order;  ///< member names as they appear
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& s) : s_(s) {}
  Json document() {
    Json v = value();
    skip();
    if (i_ != s_.size()) fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(what + " at offset " + std::to_string(i_));
  }
  void skip() {
    while (i_ < s_.size() && std::strchr(" \t\r\n", s_[i_]) != nullptr) ++i_;
  }
  void expect(char c) {
    skip();
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  Json value() {
    skip();
    if (i_ >= s_.size()) fail("unexpected end");
    Json v;
    if (s_[i_] == '{') {
      v.kind = Json::kObject;
      ++i_;
      skip();
      if (s_[i_] == '}') return ++i_, v;
      for (;;) {
        skip();
        const std::string key = string();
        expect(':');
        if (v.members.count(key)) fail("duplicate key " + key);
        v.members[key] = value();
        v.order.push_back(key);
        skip();
        if (s_[i_] == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return v;
      }
    }
    if (s_[i_] == '[') {
      v.kind = Json::kArray;
      ++i_;
      skip();
      if (s_[i_] == ']') return ++i_, v;
      for (;;) {
        v.items.push_back(value());
        skip();
        if (s_[i_] == ',') {
          ++i_;
          continue;
        }
        expect(']');
        return v;
      }
    }
    if (s_[i_] == '"') {
      v.kind = Json::kString;
      v.text = string();
      return v;
    }
    if (s_.compare(i_, 4, "null") == 0) return i_ += 4, v;
    const std::size_t from = i_;
    while (i_ < s_.size() && std::strchr("+-0123456789.eE", s_[i_]) != nullptr) ++i_;
    if (i_ == from) fail("not a value");
    v.kind = Json::kNumber;
    v.text = s_.substr(from, i_ - from);
    return v;
  }
  std::string string() {
    if (s_[i_] != '"') fail("expected a string");
    ++i_;
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      const char c = s_[i_++];
      if (static_cast<unsigned char>(c) < 0x20) fail("raw control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = s_[i_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case 'r':
          out += '\r';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'u': {
          const unsigned code = std::stoul(s_.substr(i_, 4), nullptr, 16);
          if (code >= 0x80) fail("only ASCII \\u escapes expected");
          out += static_cast<char>(code);
          i_ += 4;
          break;
        }
        default:
          fail("bad escape");
      }
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

TEST_F(OutputTest, RunJsonHoldsEveryFieldExactly) {
  RunSummary s;
  s.particles = 12345678901234567ull;  // beyond a double's integers: must stay exact
  s.fluid_particles = 20000;
  s.steps = 4567;
  s.sim_time = 1.5000000000000002;
  s.wall_seconds = 12.345678901234567;
  s.ns_per_particle_step = 123.456;
  s.interactions_per_second = 3.2e9;
  s.ranks = 4;
  s.threads = 16;
  s.peak_memory_bytes = 18446744073709551615ull;
  s.excluded = {{"out of domain", 3}, {"not finite", 1}};
  s.dt_clamped = 2;
  s.no_penetration = (std::uint64_t{1} << 40) + 5;
  s.shifting = 3;
  s.shift_moved = (std::uint64_t{1} << 42) + 1;
  s.shift_capped = (std::uint64_t{1} << 41) + 9;
  s.exit_reason = "unstable: \"rho\" \\ NaN\nat\tparticle 7 \x01";
  s.kernel = "wendland";
  s.viscosity = "artificial";
  s.density_diffusion = "fourtakas";
  s.integrator = "symplectic";
  s.rebalances = 3;
  s.halo_passes_hidden = 0.75;
  RankFigures r0;
  r0.rank = 0;
  r0.particles = 10;
  r0.halo_particles = 2.5;
  r0.halo_sent = 3.25;
  r0.neighbour_ranks = 3;
  r0.compute_seconds = 1.5;
  r0.communication_seconds = 0.25;
  r0.wait_seconds = 0.125;
  r0.migrated_out = 7;
  RankFigures r1 = r0;
  r1.rank = 1;
  r1.particles = 12;
  s.per_rank = {r0, r1};
  write_run_json(rundir(), s);
  EXPECT_EQ(listing(), std::vector<std::string>{"run.json"});
  const std::string text = file_text(path("run.json"));
  Json j;
  ASSERT_NO_THROW(j = JsonReader(text).document()) << text;
  ASSERT_EQ(j.kind, Json::kObject);
  const std::vector<std::string> keys = {"particles",
                                         "fluid_particles",
                                         "steps",
                                         "sim_time",
                                         "wall_seconds",
                                         "ns_per_particle_step",
                                         "interactions_per_second",
                                         "ranks",
                                         "threads",
                                         "peak_memory_bytes",
                                         "excluded",
                                         "dt_clamped",
                                         "no_penetration",
                                         "shifting",
                                         "shift_moved",
                                         "shift_capped",
                                         "exit_reason",
                                         "kernel",
                                         "viscosity",
                                         "density_diffusion",
                                         "integrator",
                                         "rebalances",
                                         "halo_passes_hidden",
                                         "per_rank"};
  EXPECT_EQ(j.order, keys);
  EXPECT_EQ(j.members.at("rebalances").text, "3");
  EXPECT_EQ(j.members.at("no_penetration").text, "1099511627781");
  EXPECT_EQ(j.members.at("shifting").text, "3");
  EXPECT_EQ(j.members.at("shift_moved").text, "4398046511105");
  EXPECT_EQ(j.members.at("shift_capped").text, "2199023255561");
  EXPECT_EQ(std::strtod(j.members.at("halo_passes_hidden").text.c_str(), nullptr), 0.75);
  const Json& ranks = j.members.at("per_rank");
  ASSERT_EQ(ranks.kind, Json::kArray);
  ASSERT_EQ(ranks.items.size(), 2u);
  const std::vector<std::string> rank_keys = {"rank",
                                              "particles",
                                              "halo_particles",
                                              "halo_sent",
                                              "neighbour_ranks",
                                              "compute_seconds",
                                              "communication_seconds",
                                              "wait_seconds",
                                              "migrated_out"};
  EXPECT_EQ(ranks.items[1].order, rank_keys);
  EXPECT_EQ(ranks.items[1].members.at("rank").text, "1");
  EXPECT_EQ(ranks.items[1].members.at("particles").text, "12");
  EXPECT_EQ(std::strtod(ranks.items[0].members.at("halo_sent").text.c_str(), nullptr), 3.25);
  EXPECT_EQ(std::strtod(ranks.items[0].members.at("wait_seconds").text.c_str(), nullptr), 0.125);
  EXPECT_EQ(ranks.items[0].members.at("migrated_out").text, "7");
  const auto num = [&](const char* k) { return j.members.at(k).text; };
  const auto real = [&](const char* k) { return std::strtod(num(k).c_str(), nullptr); };
  EXPECT_EQ(num("particles"), "12345678901234567");
  EXPECT_EQ(num("fluid_particles"), "20000");
  EXPECT_EQ(num("steps"), "4567");
  EXPECT_EQ(real("sim_time"), s.sim_time);
  EXPECT_EQ(real("wall_seconds"), s.wall_seconds);
  EXPECT_EQ(real("ns_per_particle_step"), s.ns_per_particle_step);
  EXPECT_EQ(real("interactions_per_second"), s.interactions_per_second);
  EXPECT_EQ(num("ranks"), "4");
  EXPECT_EQ(num("threads"), "16");
  EXPECT_EQ(num("peak_memory_bytes"), "18446744073709551615");
  EXPECT_EQ(num("dt_clamped"), "2");
  const Json& excluded = j.members.at("excluded");
  ASSERT_EQ(excluded.kind, Json::kObject);
  EXPECT_EQ(excluded.members.size(), 2u);
  EXPECT_EQ(excluded.members.at("out of domain").text, "3");
  EXPECT_EQ(excluded.members.at("not finite").text, "1");
  EXPECT_EQ(j.members.at("exit_reason").kind, Json::kString);
  EXPECT_EQ(j.members.at("exit_reason").text, s.exit_reason);
  EXPECT_EQ(j.members.at("integrator").text, "symplectic");
  EXPECT_EQ(j.members.at("density_diffusion").text, "fourtakas");
}

TEST_F(OutputTest, RunJsonWritesNonFiniteNumbersAsNullAndEmptyExcludedAsAnObject) {
  RunSummary s;
  s.ns_per_particle_step = std::numeric_limits<double>::quiet_NaN();
  s.interactions_per_second = std::numeric_limits<double>::infinity();
  const Json j = JsonReader(run_json_text(s)).document();
  EXPECT_EQ(j.members.at("ns_per_particle_step").kind, Json::kNull);
  EXPECT_EQ(j.members.at("interactions_per_second").kind, Json::kNull);
  EXPECT_EQ(j.members.at("excluded").kind, Json::kObject);
  EXPECT_TRUE(j.members.at("excluded").members.empty());
  EXPECT_EQ(j.members.at("exit_reason").text, "");
  EXPECT_EQ(j.members.at("per_rank").kind, Json::kArray);
  EXPECT_TRUE(j.members.at("per_rank").items.empty());
}

// ---- progress

TEST(ProgressLine, ShowsTimePercentStepDtParticlesAndEta) {
  // 0.512 of 1.5 s simulated in 43.012 s of wall time: 83 s to go.
  EXPECT_EQ(progress_line(0.512, 1.5, 1234, 1.2e-5, 21001, 83 * 0.512 / 0.988),
            "t 0.512/1.500 s (34.1%)  step 1234  dt 1.2e-05  particles 21001  ETA 1m23s");
  EXPECT_NE(progress_line(0.0, 1.5, 0, 1e-4, 10, 5.0).find("ETA --"), std::string::npos);
  EXPECT_NE(progress_line(0.5, 1.0, 10, 1e-4, 10, 45.0).find("ETA 45s"), std::string::npos);
  EXPECT_NE(progress_line(0.1, 1.0, 10, 1e-4, 10, 835.0).find("ETA 2h05m"), std::string::npos);
  EXPECT_NE(progress_line(1.0, 1.0, 10, 1e-4, 10, 9.0).find("(100.0%)"), std::string::npos);
  EXPECT_NE(progress_line(1.0, 1.0, 10, 1e-4, 10, 9.0).find("ETA 0s"), std::string::npos);
}

TEST(Progress, OffATerminalPrintsPlainLinesAtTheIntervalAndAtFinish) {
  ::testing::internal::CaptureStdout();  // stdout is then a file, not a terminal
  {
    Progress p(1.0, true, 3600);
    p.update(0.1, 1, 1e-3, 100);  // printed: the first
    p.update(0.2, 2, 1e-3, 100);  // within the interval: not printed
    p.update(0.3, 3, 1e-3, 99);
    p.finish();                  // the last state
    p.finish();                  // once only
    p.update(0.4, 4, 1e-3, 99);  // after finish: nothing
  }
  {
    Progress off(1.0, false);
    off.update(0.5, 5, 1e-3, 100);
    off.finish();
  }
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(out.find('\r'), std::string::npos);
  ASSERT_EQ(std::count(out.begin(), out.end(), '\n'), 2) << out;
  EXPECT_EQ(out.find("t 0.100/1.000 s (10.0%)  step 1  dt 1.0e-03  particles 100  ETA "), 0u)
      << out;
  EXPECT_NE(out.find("\nt 0.300/1.000 s (30.0%)  step 3  dt 1.0e-03  particles 99  ETA "),
            std::string::npos)
      << out;
}

TEST(Progress, OnATerminalRewritesOneLinePaddedOverTheOldOne) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0)
    GTEST_SKIP() << "no pseudo-terminal here";
  const int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(slave, 0);
  std::fflush(stdout);
  const int saved = dup(STDOUT_FILENO);
  dup2(slave, STDOUT_FILENO);
  {
    Progress p(1.0, true);
    p.update(0.25, 10, 1e-3, 123456789);  // shown
    p.update(0.5, 20, 1e-3, 7);           // within the refresh limit: kept for finish
    p.finish();
  }
  std::fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  close(slave);
  std::string out;
  char buf[512];
  fcntl(master, F_SETFL, O_NONBLOCK);
  for (ssize_t got; (got = read(master, buf, sizeof buf)) > 0;) out.append(buf, got);
  close(master);
  std::erase(out, '\n');  // the terminal may turn "\n" into "\r\n"
  const std::string first = progress_line(0.25, 1.0, 10, 1e-3, 123456789, 0).substr(0, 55);
  ASSERT_EQ(out.find("\r" + first), 0u) << out;
  const std::size_t second =
      out.find("\rt 0.500/1.000 s (50.0%)  step 20  dt 1.0e-03  particles 7  ETA ");
  ASSERT_NE(second, std::string::npos) << out;
  // The second line is padded to the width of the first.
  const std::size_t first_width = second;  // "\r" + line
  std::string tail = out.substr(second);
  if (!tail.empty() && tail.back() == '\r') tail.pop_back();
  EXPECT_EQ(tail.size(), first_width) << out;
  EXPECT_EQ(tail.find_last_not_of(' ') + 1 < tail.size(), true) << "no padding: " << out;
}

}  // namespace
}  // namespace sph::solver
