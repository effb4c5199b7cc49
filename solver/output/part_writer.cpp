// PartWriter: parts/part_NNNN.h5, the parts.xdmf index over them, and parts/excluded.h5
// (docs/FORMATS.md, "Part files and parts.xdmf" and "parts/excluded.h5"). In parallel the
// HDF5 files are written collectively; the directory listing, removals and parts.xdmf are
// rank 0's, and every rank keeps the same list of entries.

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <system_error>

#include <type_traits>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_util.hpp"
#include "io/part_names.hpp"
#include "io/particle_file.hpp"
#include "solver/output/excluded_io.hpp"
#include "solver/output/run_output.hpp"
#include "solver/output/type_counts.hpp"
#include "solver/parallel/ranks.hpp"

namespace sph::solver {
namespace {

namespace fs = std::filesystem;

/// Shortest text that reads back as exactly `v` (locale-independent).
std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// `part_NNNN.h5:/name` as a DataItem of `dims` values of the given XDMF number type.
std::string data_item(const std::string& file, const char* name, const std::string& dims,
                      const char* number_type, int precision) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">parts/" + file + ":/" + name +
         "</DataItem>";
}

std::string attribute(const char* name, const char* kind, const std::string& item) {
  return std::string("        <Attribute Name=\"") + name + "\" AttributeType=\"" + kind +
         "\" Center=\"Node\">\n          " + item + "\n        </Attribute>\n";
}

/// Appends the bytes of `value` to `out` (a message broadcast from rank 0).
template <class T>
void pack(std::string& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <class T>
T unpack(const std::string& in, std::size_t& at) {
  T value;
  std::memcpy(&value, in.data() + at, sizeof(T));
  at += sizeof(T);
  return value;
}

}  // namespace

PartWriter::PartWriter(const std::string& rundir, const ParticleFileHeader& base,
                       const IoComm& comm)
    : rundir_(rundir), base_(base), comm_(comm) {
  h5::on_rank0(comm_, [&] { scan_parts(); });
  share_scan();
}

void PartWriter::scan_parts() {
  const fs::path parts = fs::path(rundir_) / "parts";
  std::error_code ec;
  fs::create_directories(parts, ec);
  if (ec) throw IoError(parts.string(), "cannot create the directory: " + ec.message());
  for (const fs::directory_entry& file : fs::directory_iterator(parts, ec)) {
    const std::optional<int> index = part_index(file.path().filename().string());
    if (!index) continue;
    const std::string path = file.path().string();
    try {
      const ParticleFileHeader h = read_particle_header(path);
      int id_bytes = 4;
      try {
        h5::Id f = h5::open_file(path, false);
        id_bytes = static_cast<int>(h5::stored_size(f.get(), "id"));
      } catch (const h5::H5Failure& e) {
        throw IoError(path, e.what());
      }
      entries_.push_back({*index, h.time, h.total(), h.dim, id_bytes});
    } catch (const IoError& e) {
      unreadable_.emplace_back(*index, e.what());
    }
  }
  if (ec) throw IoError(parts.string(), "cannot list the directory: " + ec.message());
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.index < b.index; });
  std::sort(unreadable_.begin(), unreadable_.end());
}

void PartWriter::share_scan() {
  if (!comm_.parallel) return;
  std::string message;
  if (h5::rank_of(comm_) == 0) {
    pack(message, entries_.size());
    for (const Entry& e : entries_) pack(message, e);
    pack(message, unreadable_.size());
    for (const auto& [index, text] : unreadable_) {
      pack(message, index);
      pack(message, text.size());
      message += text;
    }
  }
  h5::broadcast(comm_, message);
  if (h5::rank_of(comm_) == 0) return;
  std::size_t at = 0;
  entries_.resize(unpack<std::size_t>(message, at));
  for (Entry& e : entries_) e = unpack<Entry>(message, at);
  unreadable_.resize(unpack<std::size_t>(message, at));
  for (auto& [index, text] : unreadable_) {
    index = unpack<int>(message, at);
    const auto length = unpack<std::size_t>(message, at);
    text = message.substr(at, length);
    at += length;
  }
}

void PartWriter::write(int index, double time, std::int64_t step, const ParticleState& s) {
  const ParticleArrays rows = arrays_in_id_order(s);
  // The rows of the lower ranks come first.
  const std::uint64_t offset = Ranks::of(comm_).exclusive_sum(rows.size());
  write_rows(index, time, step, rows, offset);
}

void PartWriter::write_rows(int index, double time, std::int64_t step, const ParticleArrays& slab,
                            std::uint64_t offset, std::span<const ExtraColumn> extra) {
  const std::string path = (fs::path(rundir_) / "parts" / part_file_name(index)).string();
  ParticleFileHeader header = base_;
  header.time = time;
  header.step = step;
  header.counts = {};
  std::string problem = index < 0 ? "the part index " + std::to_string(index) + " is negative"
                                  : count_types(slab.type, offset, header.counts);
  problem = h5::agree(comm_, problem, comm_.parallel && index >= 0);
  if (!problem.empty()) throw IoError(path, "not written: " + problem);
  // The writer stores ids in 32 bits unless the largest needs more (docs/FORMATS.md).
  std::uint64_t max_id = slab.id.empty() ? 0 : slab.id.back();
  const Ranks ranks = Ranks::of(comm_);
  ranks.sum(std::span<std::uint64_t>(header.counts));
  max_id = ranks.max(max_id);
  write_particle_file(path, header, slab, offset, comm_, extra);  // throws on every rank together

  const bool wide = max_id > std::numeric_limits<std::uint32_t>::max();
  const Entry entry{index, time, header.total(), header.dim, wide ? 8 : 4};
  const auto at = std::lower_bound(entries_.begin(), entries_.end(), index,
                                   [](const Entry& e, int i) { return e.index < i; });
  if (at != entries_.end() && at->index == index)
    *at = entry;
  else
    entries_.insert(at, entry);
  update_index();
}

std::vector<ExtraColumn> part_columns(const ParticleState& s) {
  std::vector<ExtraColumn> columns;
  for_each_field(s, [&](auto def, const auto& v) {
    using T = typename decltype(def)::type;
    if constexpr ((def.roles & kPart) != 0 && (def.roles & kFileColumn) == 0) {
      if (s.has(def.field))
        columns.push_back({field_name(def.field), element_type_of<T>(), def.width, v.data()});
    }
  });
  return columns;
}

void PartWriter::write_excluded(const std::vector<ExcludedParticle>& excluded) {
  write_excluded_file((fs::path(rundir_) / "parts" / "excluded.h5").string(), excluded, comm_);
}

std::vector<std::string> PartWriter::unreadable_parts() const {
  std::vector<std::string> messages;
  for (const auto& [index, message] : unreadable_) messages.push_back(message);
  return messages;
}

void PartWriter::forget_from(int first) {
  h5::on_rank0(comm_, [&] {
    const fs::path parts = fs::path(rundir_) / "parts";
    std::error_code ec;
    std::vector<fs::path> doomed;
    for (const fs::directory_entry& file : fs::directory_iterator(parts, ec)) {
      const std::optional<int> index = part_index(file.path().filename().string());
      if (index && *index >= first) doomed.push_back(file.path());
    }
    if (ec) throw IoError(parts.string(), "cannot list the directory: " + ec.message());
    for (const fs::path& file : doomed) {
      fs::remove(file, ec);
      if (ec) throw IoError(file.string(), "cannot remove the file: " + ec.message());
    }
  });
  std::erase_if(entries_, [first](const Entry& e) { return e.index >= first; });
  std::erase_if(unreadable_, [first](const auto& u) { return u.first >= first; });
  update_index();
}

void PartWriter::update_index() const {
  h5::on_rank0(comm_, [&] {
    const fs::path xdmf = fs::path(rundir_) / "parts.xdmf";
    if (!entries_.empty()) {
      write_file_atomically(xdmf.string(), xdmf_text());
    } else {
      std::error_code ec;
      fs::remove(xdmf, ec);
      if (ec) throw IoError(xdmf.string(), "cannot remove the file: " + ec.message());
    }
  });
}

std::string PartWriter::xdmf_text() const {
  std::string x =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"parts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& e : entries_) {
    const std::string file = part_file_name(e.index);
    const std::string n = std::to_string(e.count);
    const std::string n3 = n + " 3";
    x += "      <Grid Name=\"" + file.substr(0, file.size() - 3) + "\" GridType=\"Uniform\">\n";
    x += "        <Time Value=\"" + number_text(e.time) + "\"/>\n";
    x += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
         "\" NodesPerElement=\"1\"/>\n";
    x += "        <Geometry GeometryType=\"XYZ\">\n          " +
         data_item(file, "pos", n3, "Float", 8) + "\n        </Geometry>\n";
    x += attribute("vel", "Vector", data_item(file, "vel", n3, "Float", 4));
    x += attribute("rho", "Scalar", data_item(file, "rho", n, "Float", 4));
    // 64-bit ids are announced as signed: the XDMF3 reader has no unsigned 64-bit type.
    x += attribute(
        "id", "Scalar",
        e.id_bytes == 8 ? data_item(file, "id", n, "Int", 8) : data_item(file, "id", n, "UInt", 4));
    x += attribute("type", "Scalar", data_item(file, "type", n, "UChar", 1));
    x += attribute("mk", "Scalar", data_item(file, "mk", n, "UShort", 2));
    x += "      </Grid>\n";
  }
  x += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x;
}

}  // namespace sph::solver
