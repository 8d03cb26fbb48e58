#pragma once
/// Adds the wall time from construction to the end of the scope to a total [s]: the timings that
/// solvers report per step (cutting, assembly, solve, ...).
#include <chrono>

namespace wmbp {

class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(&total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace wmbp
