#pragma once
// HDF5 particle files (initial.h5, parts/part_NNNN.h5): the run directory's particle format.
// Rows are ordered by particle id; a rank writes or reads one contiguous slab of rows, and all
// ranks of an IoComm call these functions together. Files are written under a temporary name
// and renamed when complete.

#include <cstdint>
#include <span>
#include <string>

#include "io/io_comm.hpp"
#include "io/particle_arrays.hpp"

namespace sph {

/// The rows [offset, offset + count) of a file with `total` rows.
struct RowSlab {
  std::uint64_t offset = 0;
  std::uint64_t count = 0;
};

/// Rows [r T / N, (r + 1) T / N) of T rows, for rank r of N: the even slab each rank reads of
/// a file whatever number of ranks wrote it.
RowSlab even_slab(std::uint64_t total, int rank, int ranks);

/// A dataset written beside the particle columns: this rank's rows of it, `width` values a row
/// of element type `type`, at `data` (as many rows as the particle slab).
struct ExtraColumn {
  std::string name;
  ElementType type = ElementType::kF32;
  int width = 1;
  const void* data = nullptr;
};

/// Writes `local` as rows [offset, offset + local.size()) of `path`. `header.total()` is the
/// global row count; in serial use, `local` holds every row and offset is 0. The ranks' slabs
/// must tile [0, total) with ids increasing and match header.counts. Ids are stored as uint32
/// when the largest id fits, else uint64. `extra` adds datasets (the same list on every rank).
/// Throws IoError; leaves no file under `path` on failure.
void write_particle_file(const std::string& path, const ParticleFileHeader& header,
                         const ParticleArrays& local, std::uint64_t offset,
                         const IoComm& comm = IoComm::serial(),
                         std::span<const ExtraColumn> extra = {});

/// Reads and validates the root attributes (version, dim, counts, constants) and the shape and
/// type of every dataset; a file that fails is an IoError naming what is wrong.
ParticleFileHeader read_particle_header(const std::string& path,
                                        const IoComm& comm = IoComm::serial());

/// Reads rows `slab` of `path` (validated as read_particle_header does).
ParticleArrays read_particle_rows(const std::string& path, RowSlab slab,
                                  const IoComm& comm = IoComm::serial());

/// Reads a whole file serially.
ParticleArrays read_particle_file(const std::string& path, ParticleFileHeader* header = nullptr);

}  // namespace sph
