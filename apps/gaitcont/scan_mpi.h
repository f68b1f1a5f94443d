// The MPI distribution of `gaitcont scan` (scan_mpi.cc; stubs when built without MPI). MPI
// stays out of the library: the library solves lines (scan/scan.h), scan_mpi.cc moves them
// between ranks.
#pragma once

#include <string_view>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gaitcont/scan/scan.h"

namespace gaitcont::cli {

struct MpiWorld {
  bool active = false;  // launched by mpirun with more than one rank, MPI initialised
  int rank = 0;
  int size = 1;
};
// Initialises MPI when the environment says mpirun started us (OMPI_COMM_WORLD_SIZE, PMI_SIZE
// or PMIX_RANK set) and finalises it when destroyed; otherwise does nothing, so the plain
// binary pays no MPI start-up. Throws std::invalid_argument when launched with several ranks
// by a binary built without MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  const MpiWorld& world() const { return world_; }
  // All ranks leave together from here on (bad input agreed on): an exception then finalises
  // MPI; otherwise an exception leaving a rank aborts the job (the others would wait).
  void ExitTogether() { together_ = true; }
  // Before an exception leaves a rank that will abort the job: prints
  // "gaitcont: failed on MPI rank R: WHAT" to stderr (nothing when the ranks leave together
  // or no job runs, where main() reports the error itself).
  void ReportAbort(std::string_view what) const;

 private:
  MpiWorld world_;
  bool together_ = false;
};
// True when `ok` on every rank.
bool MpiAllOk(const MpiWorld& world, bool ok);
// Rank 0's list, on every rank.
std::vector<long> MpiBroadcastLines(const MpiWorld& world, std::vector<long> lines);
struct MpiRun {
  long computed = 0;  // lines computed by all ranks (rank 0's count)
  bool interrupted = false;
};
// Distributes `todo` by blocks over the ranks (threads within each); on rank 0 every finished
// line is appended to `checkpoint` (may be null) and `lines`, and `progress` is called.
MpiRun MpiComputeLines(const MpiWorld& world, const ScanSetup& setup, const std::vector<long>& todo,
                       int threads, long stop_after, ScanCheckpoint* checkpoint,
                       std::map<long, std::string>* lines,
                       const std::function<void(long points)>& progress);

}  // namespace gaitcont::cli
