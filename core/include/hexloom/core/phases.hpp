#pragma once
/// @file phases.hpp
/// Named phases of the meshing pipeline, timed where they run: wall seconds and the process's CPU seconds (every
/// thread's, so 2 busy threads count twice) summed per name, how often each ran, and the process's peak resident
/// memory at its end. On a shared machine the CPU seconds are the steadier figure. `hexloom --timing` prints the table when the run ends
/// (bench/e2e/woven_brick.sh reads it). A phase inside another has a name beginning with the outer one's and "/":
/// its time is part of the outer one's too.
#include <cstddef>
#include <string>
#include <vector>

#include "hexloom/core/timer.hpp"

namespace hexloom::phases {

struct Row {
  std::string name;
  double seconds = 0;
  double cpu_seconds = 0;  ///< CPU time of the whole process (all threads) while the phase ran
  std::size_t runs = 0;
  double peak_rss_mb = 0;  ///< the process's peak resident set (MB) at the end of the phase's last run
};

/// Times one run of phase `name` from construction to destruction.
class Scope {
 public:
  explicit Scope(const char* name);
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  const char* name_;
  Timer timer_;
  double cpu0_ = 0;
};

/// Every phase that ran, in the order each first started.
std::vector<Row> table();
/// The table as text: one line per phase, "name  seconds  cpu s  runs  peak MB".
std::string format_table();
void reset();
/// The process's peak resident set so far, in MB.
double peak_rss_mb();
/// The CPU seconds the process (all its threads) has used so far.
double process_cpu_seconds();

}  // namespace hexloom::phases
