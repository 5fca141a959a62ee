#pragma once
/// @file phases.hpp
/// Named phases of the meshing pipeline, timed where they run: wall seconds summed per name, how often each ran,
/// and the process's peak resident memory at its end. `hexloom --timing` prints the table when the run ends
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
};

/// Every phase that ran, in the order each first started.
std::vector<Row> table();
/// The table as text: one line per phase, "name  seconds  runs  peak MB".
std::string format_table();
void reset();
/// The process's peak resident set so far, in MB.
double peak_rss_mb();

}  // namespace hexloom::phases
