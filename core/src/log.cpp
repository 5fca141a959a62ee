#include "hexloom/core/log.hpp"

#include <cstdio>
#include <mutex>

namespace hexloom::log {
namespace {
std::mutex g_mutex;
Level g_level = Level::Info;
Sink g_sink = [](Level lv, std::string_view, std::string_view msg) {
  std::FILE* out = lv >= Level::Warning ? stderr : stdout;
  const char* prefix = lv == Level::Warning ? "warning: " : "";  // errors carry their own location prefix
  std::fprintf(out, "%s%.*s\n", prefix, static_cast<int>(msg.size()), msg.data());
  std::fflush(out);
};
}  // namespace

Sink set_sink(Sink sink) {
  std::lock_guard lock(g_mutex);
  std::swap(g_sink, sink);
  return sink;
}
void set_level(Level level) { g_level = level; }
Level level() { return g_level; }
void write(Level lv, std::string_view channel, std::string_view message) {
  if (lv < g_level) return;
  std::lock_guard lock(g_mutex);
  if (g_sink) g_sink(lv, channel, message);
}
}  // namespace hexloom::log
