#pragma once
/// @file mpi.hpp
/// A study over MPI ranks (OpenMPI): `mpirun -np N dermadyn study STUDY.yaml --out DIR`.
/// Rank 0 holds the scheduler and the store and runs cases on its own worker threads; every
/// other rank loops: it sends rank 0 its last result (or nothing) and gets back a case to run,
/// "wait" (every open search waits on cases in flight) or "stop". Messages are JSON text.
/// Rank 0 is the only process that writes results.sqlite; every rank writes its own case
/// folders under DIR/cases (a shared file system on a cluster).

#include "study/runner.hpp"

#include <filesystem>

namespace dermadyn::study {

/// True when this process was started by mpirun (OpenMPI's or a PMI launcher's environment).
[[nodiscard]] bool launched_by_mpi();

/// MPI_Init_thread (funnelled) on construction, MPI_Finalize on destruction.
class MpiSession {
public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  /// MPI_Abort on every rank (after an error on one, so that none waits for ever).
  [[noreturn]] void abort(int code) const;

private:
  int rank_ = 0;
  int size_ = 1;
};

/// Rank 0's main thread: answers the other ranks until the study is finished and each has been
/// told to stop.
void serve_ranks(Coordinator& coordinator, const MpiSession& mpi);

/// Ranks above 0: runs the cases rank 0 hands out until told to stop (std::logic_error on
/// rank 0, which coordinates instead).
void work_for_rank0(const std::filesystem::path& out, const MpiSession& mpi);

} // namespace dermadyn::study
