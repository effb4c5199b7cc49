#include "partvtk/convert.hpp"

#include <omp.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <map>
#include <sstream>
#include <system_error>

#include "core/error.hpp"
#include "core/memory.hpp"
#include "io/atomic_file.hpp"
#include "io/excluded_file.hpp"
#include "io/particle_file.hpp"
#include "vtk/pvd_file.hpp"

namespace sph::partvtk {
namespace {

namespace fs = std::filesystem;

/// Memory one part in flight takes per particle: the rows read (51 bytes) and the poly data
/// built from them (points, vertex cells and arrays, about 71 bytes), rounded up.
constexpr std::uint64_t kBytesPerParticle = 128;

/// The threads to use: the request (or all cores), no more than parts, and no more than half
/// the available memory holds parts of `max_rows` rows at once.
int thread_count(int requested, std::size_t parts, std::uint64_t max_rows) {
  std::uint64_t t = requested > 0 ? requested : omp_get_max_threads();
  t = std::min<std::uint64_t>(t, parts);
  const std::uint64_t memory = available_memory_bytes();
  if (memory > 0) {
    const std::uint64_t per_part = max_rows * kBytesPerParticle + (64u << 20);
    t = std::min<std::uint64_t>(t, std::max<std::uint64_t>(1, memory / 2 / per_part));
  }
  return static_cast<int>(std::max<std::uint64_t>(t, 1));
}

/// "--types fluid --mk 10-12" as given (for messages).
SourceLocation selection_where(const ParticleSelection& s) {
  std::string text = "--types " + describe_types(s.types);
  if (!s.mk.empty()) {
    text += " --mk ";
    for (std::size_t k = 0; k < s.mk.size(); ++k) {
      if (k) text += ",";
      text += std::to_string(s.mk[k].first);
      if (s.mk[k].last != s.mk[k].first) text += "-" + std::to_string(s.mk[k].last);
    }
  }
  return {text, 0, {}};
}

/// "fixed mk 0-1, fluid mk 2": the mk values of each type in `a`, as ranges.
std::string present_text(const ParticleArrays& a) {
  std::map<int, std::vector<bool>> seen;  // type -> mk present
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::vector<bool>& mk = seen[a.type[i]];
    if (mk.empty()) mk.assign(65536, false);
    mk[a.mk[i]] = true;
  }
  std::string out;
  for (const auto& [type, mk] : seen) {
    if (!out.empty()) out += ", ";
    out += particle_type_name(static_cast<ParticleType>(type));
    out += " mk ";
    bool first = true;
    for (int v = 0; v < 65536; ++v) {
      if (!mk[v]) continue;
      int w = v;
      while (w + 1 < 65536 && mk[w + 1]) ++w;
      out += (first ? "" : ",") + std::to_string(v) + (w > v ? "-" + std::to_string(w) : "");
      first = false;
      v = w;
    }
  }
  return out.empty() ? "no particles" : out;
}

std::string parts_text(const std::vector<PartFile>& parts) {
  return parts.size() == 1 ? parts.front().stem + ".h5"
                           : parts.front().stem + ".h5 to " + parts.back().stem + ".h5";
}

/// One part in flight.
struct Job {
  ConvertedPart result;
  ParticleFileHeader header;
  std::string final_path, temporary;
  bool written = false;           ///< the temporary exists
  std::vector<BodyState> bodies;  ///< with --bodies: the bodies at the part's time
  std::string bodies_final, bodies_temporary;
  bool bodies_written = false;  ///< the bodies' temporary exists
  std::exception_ptr failure;   ///< what went wrong, if anything
};

/// Removes a temporary file we may have written; never a directory someone put in its way.
void discard_file(const std::string& temporary) noexcept {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(temporary, ec))) discard_temporary(temporary);
}

void discard(std::vector<Job>& jobs) noexcept {
  for (Job& j : jobs) {
    if (j.written) discard_file(j.temporary);
    if (j.bodies_written) discard_file(j.bodies_temporary);
  }
}

/// Converts one part to its temporary file.
void convert_part(Job& job, const ConvertOptions& o) {
  ParticleArrays rows;
  // The HDF5 library (a parallel build) is not thread-safe: one read at a time. The VTK work,
  // which takes most of the time (building arrays, compressing), runs in parallel. No
  // exception may leave a critical region: it is carried out and rethrown.
  std::exception_ptr read_failure;
#pragma omp critical(partvtk_hdf5)
  {
    try {
      rows = read_particle_file(job.result.part.path);
    } catch (...) {
      read_failure = std::current_exception();
    }
  }
  if (read_failure) std::rethrow_exception(read_failure);
  const std::vector<std::size_t> chosen = selected_rows(rows, o.selection);
  const ParticleFileHeader& h = job.header;
  const TaitEos eos{h.rho0, h.b, h.gamma};
  vtkSmartPointer<vtkPolyData> poly = particle_polydata(rows, chosen, eos, o.vars);
  vtkSmartPointer<vtkPolyData> bodies;
  if (o.bodies) bodies = bodies_polydata(rows, job.bodies, h.dp, job.result.part.path);
  rows = ParticleArrays{};  // free the rows before compressing
  job.written = true;       // from here on a temporary may exist
  write_polydata(job.temporary, job.final_path, poly, o.compressor);
  if (o.bodies) {
    job.bodies_written = true;
    write_polydata(job.bodies_temporary, job.bodies_final, bodies, o.compressor);
  }
  job.result.particles = h.total();
  job.result.written = chosen.size();
}

}  // namespace

ConvertReport convert_run(const ConvertOptions& o, const ProgressFn& progress) {
  // ---- every check before the first file is written
  const std::vector<PartFile> parts = select_parts(list_parts(o.rundir), o.first, o.last);
  if (!o.selection.any_type())
    throw InputError(selection_where(o.selection), "selects no particle type",
                     "name at least one of fluid, bound, fixed, moving, floating");
  std::vector<Job> jobs(parts.size());
  std::map<int, BodySeries> body_series;
  if (o.bodies) body_series = read_body_series(o.rundir);
  const fs::path outdir = o.outdir.empty() ? fs::path(o.rundir) / "vtk" : fs::path(o.outdir);
  std::uint64_t typed = 0, max_rows = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    Job& j = jobs[k];
    j.result.part = parts[k];
    j.header = read_particle_header(parts[k].path);  // IoError for a corrupt file
    j.result.time = j.header.time;
    if (o.vars.press && !(j.header.rho0 > 0))
      throw IoError(parts[k].path, "root attribute rho0 is " + std::to_string(j.header.rho0) +
                                       ": no pressure can be derived from the density (leave "
                                       "press out of --vars to convert the file anyway)");
    for (int t = 0; t < kParticleTypeCount; ++t)
      if (o.selection.types[t]) typed += j.header.counts[t];
    max_rows = std::max(max_rows, j.header.total());
    j.final_path = (outdir / (parts[k].stem + ".vtp")).string();
    j.temporary = temporary_path_for(j.final_path);
    if (o.bodies) {
      j.bodies = bodies_at(body_series, j.header.time, parts[k].stem + ".h5");
      std::string stem = parts[k].stem;
      stem.replace(0, 4, "bodies");  // part_NNNN -> bodies_NNNN
      j.bodies_final = (outdir / (stem + ".vtp")).string();
      j.bodies_temporary = temporary_path_for(j.bodies_final);
    }
  }
  if (typed == 0) {
    std::string held;
    const auto& c = jobs.front().header.counts;
    for (int t = 0; t < kParticleTypeCount; ++t)
      if (c[t] > 0)
        held += std::string(held.empty() ? "" : ", ") + std::to_string(c[t]) + " " +
                particle_type_name(static_cast<ParticleType>(t));
    throw InputError(selection_where(o.selection), "selects no particle in " + parts_text(parts),
                     "the first of them holds " + (held.empty() ? std::string("none") : held) +
                         "; choose --types among those");
  }
  std::vector<ExcludedParticle> excluded;
  ConvertReport report;
  report.outdir = outdir.string();
  const std::string excluded_path = (fs::path(o.rundir) / "parts" / "excluded.h5").string();
  std::error_code ec;
  if (o.excluded) {
    report.excluded_file_found = fs::exists(excluded_path, ec);
    if (report.excluded_file_found) excluded = read_excluded_file(excluded_path);
  }
  fs::create_directories(outdir, ec);
  if (ec || !fs::is_directory(outdir))
    throw IoError(outdir.string(), "cannot create the output directory" +
                                       (ec ? ": " + ec.message() : std::string()) +
                                       "; choose another with --out");

  // ---- the parts, in parallel, each to its temporary name
  report.threads = thread_count(o.threads, jobs.size(), max_rows);
  std::size_t done = 0;
  bool failed = false;
  const long count = static_cast<long>(jobs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(report.threads)
  for (long k = 0; k < count; ++k) {
    bool skip;
#pragma omp atomic read
    skip = failed;
    if (skip || (o.stop && o.stop->load())) continue;
    Job& j = jobs[k];
    try {
      convert_part(j, o);
    } catch (...) {
      j.failure = std::current_exception();
#pragma omp atomic write
      failed = true;
      continue;
    }
#pragma omp critical(partvtk_progress)
    {
      ++done;
      try {
        if (progress) progress(done, jobs.size(), j.result);
      } catch (...) {  // a display problem is no reason to stop
      }
    }
  }
  for (Job& j : jobs) {  // the first failure in part order: the same message for any threads
    if (!j.failure) continue;
    discard(jobs);
    std::rethrow_exception(j.failure);
  }
  if (o.stop && o.stop->load()) {
    discard(jobs);
    report.interrupted = true;
    return report;
  }
  for (const Job& j : jobs) report.points += j.result.written;
  if (report.points == 0) {
    discard(jobs);
    const ParticleArrays first = read_particle_file(jobs.front().result.part.path);
    throw InputError(
        selection_where(o.selection), "selects no particle in " + parts_text(parts),
        "the first of them holds " + present_text(first) + "; choose --types and --mk among those");
  }

  // ---- the excluded particles
  const std::string excluded_final = (outdir / "excluded.vtp").string();
  const std::string excluded_temporary = temporary_path_for(excluded_final);
  if (o.excluded) {
    try {
      std::vector<std::size_t> rows;
      for (std::size_t i = 0; i < excluded.size(); ++i)
        if (o.selection.selects(excluded[i].type, excluded[i].mk)) rows.push_back(i);
      const ParticleFileHeader& h = jobs.front().header;
      write_polydata(excluded_temporary, excluded_final,
                     excluded_polydata(excluded, rows, TaitEos{h.rho0, h.b, h.gamma}, o.vars),
                     o.compressor);
      report.excluded_points = rows.size();
    } catch (...) {
      discard_file(excluded_temporary);
      discard(jobs);
      throw;
    }
  }

  // ---- every file complete: rename them onto their final names, then the collection
  std::vector<PvdEntry> entries, body_entries;
  try {
    for (Job& j : jobs) {
      commit_temporary(j.temporary, j.final_path);
      j.written = false;
      entries.push_back({fs::path(j.final_path).filename().string(), j.result.time});
      report.parts.push_back(j.result);
      if (o.bodies) {
        commit_temporary(j.bodies_temporary, j.bodies_final);
        j.bodies_written = false;
        body_entries.push_back({fs::path(j.bodies_final).filename().string(), j.result.time});
      }
    }
    if (o.excluded) {
      commit_temporary(excluded_temporary, excluded_final);
      report.excluded_written = true;
    }
  } catch (...) {
    discard(jobs);
    if (o.excluded) discard_file(excluded_temporary);
    throw;
  }
  write_file_atomically((outdir / "parts.pvd").string(), pvd_text(entries));
  if (o.bodies) {
    write_file_atomically((outdir / "bodies.pvd").string(), pvd_text(body_entries));
    report.bodies = body_series.size();
  }
  return report;
}

}  // namespace sph::partvtk
