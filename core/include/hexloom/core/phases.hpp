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

/// What the pipeline works on in this thread ("volume 3"), named by progress lines and budget messages; empty
/// outside a Context.
const std::string& context();
/// Sets context() for this thread from construction to destruction (the previous one comes back).
class Context {
 public:
  explicit Context(std::string label);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

 private:
  std::string previous_;
};

/// Seconds between two progress lines (default 5; 0: a line at every due() check, for tests).
void set_progress_interval(double seconds);
double progress_interval();

/// Progress lines of one long phase: the caller checks due() now and then (it reads a clock) and, when it is,
/// says how far it is; the line names the context and the phase: "volume 3: weave: 120000 moves ... (12 s)".
class Progress {
 public:
  explicit Progress(const char* phase);
  [[nodiscard]] bool due() const { return timer_.seconds() >= next_; }
  /// Log one line (channel "progress", level info) and schedule the next one.
  void say(const std::string& how_far);
  [[nodiscard]] double seconds() const { return timer_.seconds(); }

 private:
  const char* phase_;
  Timer timer_;
  double next_;
};

}  // namespace hexloom::phases
