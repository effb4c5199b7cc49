#include "solver/parallel/decomposition.hpp"

#include <zoltan.h>

#include <string>

#include "core/error.hpp"

namespace sph::solver {

/// The callbacks Zoltan calls during Zoltan_LB_Partition: the objects are the blocks passed to
/// partition(), global id (rank, index), geometry the block's centre.
struct ZoltanCallbacks {
  static int count(void* data, int* ierr) {
    *ierr = ZOLTAN_OK;
    return static_cast<int>(static_cast<Decomposition*>(data)->objects_.size());
  }
  static void list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int wgt_dim,
                   float* weights, int* ierr) {
    const auto* d = static_cast<Decomposition*>(data);
    for (std::size_t k = 0; k < d->objects_.size(); ++k) {
      gids[2 * k] = static_cast<ZOLTAN_ID_TYPE>(d->rank_);
      gids[2 * k + 1] = static_cast<ZOLTAN_ID_TYPE>(k);
      lids[k] = static_cast<ZOLTAN_ID_TYPE>(k);
      if (wgt_dim > 0) weights[k] = static_cast<float>(d->weights_[k]);
    }
    *ierr = ZOLTAN_OK;
  }
  static int dimensions(void* data, int* ierr) {
    *ierr = ZOLTAN_OK;
    return static_cast<Decomposition*>(data)->grid_.dim;
  }
  static void geometry(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int dims,
                       double* xyz, int* ierr) {
    const auto* d = static_cast<Decomposition*>(data);
    for (int k = 0; k < count; ++k) d->centre(d->objects_[lids[k]], xyz + dims * k);
    *ierr = ZOLTAN_OK;
  }
};

namespace {

void set(Zoltan_Struct* zz, const char* name, const char* value) {
  if (Zoltan_Set_Param(zz, name, value) != ZOLTAN_OK)
    throw Error(std::string("Zoltan refused parameter ") + name + " = " + value);
}

}  // namespace

Decomposition::Decomposition(MPI_Comm comm, const CellGrid& global, int block_cells)
    : comm_(comm), grid_(global), block_cells_(block_cells) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  for (int a = 0; a < 3; ++a) nb_[a] = (global.whole[a] + block_cells - 1) / block_cells;
  float version = 0;
  if (Zoltan_Initialize(0, nullptr, &version) != ZOLTAN_OK) throw Error("Zoltan_Initialize failed");
  zz_ = Zoltan_Create(comm_);
  if (zz_ == nullptr) throw Error("Zoltan_Create failed");
  set(zz_, "DEBUG_LEVEL", "0");
  set(zz_, "LB_METHOD", "HSFC");
  set(zz_, "NUM_GID_ENTRIES", "2");
  set(zz_, "NUM_LID_ENTRIES", "1");
  set(zz_, "OBJ_WEIGHT_DIM", "1");
  set(zz_, "RETURN_LISTS", "NONE");  // ownership comes from the kept cuts (owner())
  set(zz_, "KEEP_CUTS", "1");
  set(zz_, "REMAP", "0");  // part k is the k-th curve segment, rank k
  set(zz_, "IMBALANCE_TOL", "1.02");
  Zoltan_Set_Num_Obj_Fn(zz_, &ZoltanCallbacks::count, this);
  Zoltan_Set_Obj_List_Fn(zz_, &ZoltanCallbacks::list, this);
  Zoltan_Set_Num_Geom_Fn(zz_, &ZoltanCallbacks::dimensions, this);
  Zoltan_Set_Geom_Multi_Fn(zz_, &ZoltanCallbacks::geometry, this);
}

Decomposition::~Decomposition() {
  if (zz_ != nullptr) Zoltan_Destroy(&zz_);
}

void Decomposition::centre(std::uint64_t block, double* xyz) const {
  const BlockCoords b = block_coords(block);
  const double edge = grid_.cell_size * block_cells_;
  const double x = grid_.origin.x + (b[0] + 0.5) * edge;
  const double y = grid_.origin.y + (b[1] + 0.5) * edge;
  const double z = grid_.origin.z + (b[2] + 0.5) * edge;
  if (grid_.dim == 2) {
    xyz[0] = x;
    xyz[1] = z;
  } else {
    xyz[0] = x;
    xyz[1] = y;
    xyz[2] = z;
  }
}

void Decomposition::block_cells(std::uint64_t block, CellCoords& lo, CellCoords& hi) const {
  const BlockCoords b = block_coords(block);
  for (int a = 0; a < 3; ++a) {
    lo[a] = b[a] * block_cells_;
    hi[a] = std::min(lo[a] + block_cells_ - 1, grid_.whole[a] - 1);
  }
}

void Decomposition::partition(std::span<const std::uint64_t> blocks,
                              std::span<const double> weights) {
  objects_.assign(blocks.begin(), blocks.end());
  weights_.assign(weights.begin(), weights.end());
  int changes = 0, gid_entries = 0, lid_entries = 0, n_import = 0, n_export = 0;
  ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr,
                export_lids = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr,
      *export_parts = nullptr;
  const int status =
      Zoltan_LB_Partition(zz_, &changes, &gid_entries, &lid_entries, &n_import, &import_gids,
                          &import_lids, &import_procs, &import_parts, &n_export, &export_gids,
                          &export_lids, &export_procs, &export_parts);
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  // ZOLTAN_WARN: the tolerance was not met (a few heavy blocks); the cuts are still valid.
  if (status != ZOLTAN_OK && status != ZOLTAN_WARN) throw Error("Zoltan HSFC partitioning failed");
  objects_.clear();
  weights_.clear();
  owners_.clear();
  ++partitions_;
}

int Decomposition::owner(std::uint64_t block) {
  if (size_ == 1) return 0;
  const auto it = owners_.find(block);
  if (it != owners_.end()) return it->second;
  double xyz[3] = {0, 0, 0};
  centre(block, xyz);
  int proc = 0;
  if (Zoltan_LB_Point_Assign(zz_, xyz, &proc) != ZOLTAN_OK)
    throw Error("Zoltan_LB_Point_Assign failed for block " + std::to_string(block));
  owners_.emplace(block, proc);
  return proc;
}

}  // namespace sph::solver
