#ifndef ANTENNA_DRIVERS_MPI_RANKS_H_
#define ANTENNA_DRIVERS_MPI_RANKS_H_

// MPI for `mpirun -n R antenna run mc.yaml` (OpenMPI from Debian; built when
// CMake finds MPI, ANTENNA_WITH_MPI). One MpiSession per process, made in
// main before anything else: it initializes MPI only when the process was
// started by an MPI launcher (OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE in
// the environment), so a plain `antenna run` never touches MPI.

#include <memory>
#include <string>
#include <vector>

#include "core/run_control.h"

namespace antenna {

class MpiSession {
 public:
  /// The session of a process started by an MPI launcher, or null for a
  /// plain process. Throws std::runtime_error if the launcher started this
  /// process but this build has no MPI (the message says so).
  static std::unique_ptr<MpiSession> StartIfLaunched(int* argc, char*** argv);
  ~MpiSession();  ///< MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  /// The ranks of MPI_COMM_WORLD.
  const RankGroup& ranks() const;

 private:
  MpiSession();
  std::unique_ptr<RankGroup> ranks_;
};

}  // namespace antenna

#endif  // ANTENNA_DRIVERS_MPI_RANKS_H_
