// The phase timers (phases.hpp).
#include "hexloom/core/phases.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cstring>
#include <atomic>
#include <mutex>

#include "hexloom/core/log.hpp"

namespace hexloom::phases {

namespace {
std::mutex g_mutex;
std::vector<Row> g_rows;
}  // namespace

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Scope::Scope(const char* name) : name_(name) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (std::none_of(g_rows.begin(), g_rows.end(), [&](const Row& r) { return r.name == name_; }))
    g_rows.push_back(Row{name_, 0, 0, 0, 0});
  timer_ = Timer();
  cpu0_ = process_cpu_seconds();
}

Scope::~Scope() {
  const double s = timer_.seconds();
  const double cpu = process_cpu_seconds() - cpu0_;
  const double rss = peak_rss_mb();
  std::lock_guard<std::mutex> lock(g_mutex);
  auto it = std::find_if(g_rows.begin(), g_rows.end(), [&](const Row& r) { return r.name == name_; });
  if (it == g_rows.end()) it = g_rows.insert(g_rows.end(), Row{name_, 0, 0, 0, 0});
  it->seconds += s;
  it->cpu_seconds += cpu;
  ++it->runs;
  it->peak_rss_mb = rss;
}

namespace {
thread_local std::string t_context;
std::atomic<double> g_progress_interval{5.0};
}  // namespace

const std::string& context() { return t_context; }
Context::Context(std::string label) : previous_(std::move(t_context)) { t_context = std::move(label); }
Context::~Context() { t_context = std::move(previous_); }

void set_progress_interval(double seconds) { g_progress_interval = std::max(0.0, seconds); }
double progress_interval() { return g_progress_interval; }

Progress::Progress(const char* phase) : phase_(phase), next_(progress_interval()) {}

void Progress::say(const std::string& how_far) {
  const double s = timer_.seconds();
  log::info("progress", "{}{}{}: {} ({:.0f} s)", t_context, t_context.empty() ? "" : ": ", phase_, how_far, s);
  next_ = s + progress_interval();
}

std::vector<Row> table() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_rows;
}

void reset() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_rows.clear();
}

std::string format_table() {
  std::string out = fmt::format("{:<44} {:>10} {:>9} {:>6} {:>9}\n", "phase", "seconds", "cpu s", "runs", "peak MB");
  for (const Row& r : table()) {
    const auto depth = static_cast<std::size_t>(std::count(r.name.begin(), r.name.end(), '/'));
    out += fmt::format("{:<44} {:>10.3f} {:>9.3f} {:>6} {:>9.0f}\n", std::string(2 * depth, ' ') + r.name, r.seconds,
                       r.cpu_seconds, r.runs, r.peak_rss_mb);
  }
  return out;
}

}  // namespace hexloom::phases
