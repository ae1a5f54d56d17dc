#include "drivers/mpi_ranks.h"

#include <cstdlib>
#include <stdexcept>

#ifdef ANTENNA_WITH_MPI
#include <mpi.h>
#endif

namespace antenna {
namespace {

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

#ifdef ANTENNA_WITH_MPI
// The calls go to the PMPI_ names of the MPI profiling interface: Ipopt's
// sequential MUMPS (libdmumps_seq, libmumps_common_seq) exports stubs named
// MPI_Init, MPI_Comm_rank and MPI_Finalize, and the dynamic linker may bind
// ours to them (every rank then says it is rank 0). libmpi's PMPI_ symbols
// have no such twins.
class WorldRanks : public RankGroup {
 public:
  WorldRanks() {
    PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    PMPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    PMPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    PMPI_Comm_size(local, &local_size_);
    PMPI_Comm_free(&local);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_; }
  std::vector<double> GatherAtRoot(const std::vector<double>& mine) const override {
    const int count = static_cast<int>(mine.size());
    std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
    PMPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<double> all;
    if (rank_ == 0) {
      int total = 0;
      for (int q = 0; q < size_; ++q) {
        offsets[q] = total;
        total += counts[q];
      }
      all.resize(static_cast<size_t>(total));
    }
    PMPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
                MPI_COMM_WORLD);
    return all;
  }

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
};
#endif

}  // namespace

MpiSession::MpiSession() = default;

std::unique_ptr<MpiSession> MpiSession::StartIfLaunched(int* argc, char*** argv) {
  if (!LaunchedByMpi()) return nullptr;
#ifdef ANTENNA_WITH_MPI
  // Threads compute, only the main thread calls MPI.
  int provided = 0;
  PMPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  std::unique_ptr<MpiSession> s(new MpiSession());
  s->ranks_ = std::make_unique<WorldRanks>();
  return s;
#else
  (void)argc;
  (void)argv;
  throw std::runtime_error("started by an MPI launcher, but this antenna was built without MPI (CMake found none)");
#endif
}

MpiSession::~MpiSession() {
#ifdef ANTENNA_WITH_MPI
  PMPI_Finalize();
#endif
}

const RankGroup& MpiSession::ranks() const { return *ranks_; }

}  // namespace antenna
