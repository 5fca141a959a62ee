#pragma once
/// @file log.hpp
/// The one logger of the library. Library code never writes to std::cout; the CLI installs a console
/// sink and tests may install a capture sink.
#include <fmt/format.h>

#include <functional>
#include <string>
#include <string_view>

namespace hexloom::log {

enum class Level { Debug = 0, Info = 1, Warning = 2, Error = 3, Silent = 4 };

/// A sink receives every message at or above the threshold.
using Sink = std::function<void(Level, std::string_view channel, std::string_view message)>;

/// Replace the sink (the default writes Info to stdout and Warning/Error to stderr). @return the previous sink.
Sink set_sink(Sink sink);
/// Set the minimum level delivered to the sink.
void set_level(Level level);
Level level();
void write(Level level, std::string_view channel, std::string_view message);

template <class... A>
void info(std::string_view ch, fmt::format_string<A...> f, A&&... a) {
  if (level() <= Level::Info) write(Level::Info, ch, fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void warn(std::string_view ch, fmt::format_string<A...> f, A&&... a) {
  if (level() <= Level::Warning) write(Level::Warning, ch, fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void debug(std::string_view ch, fmt::format_string<A...> f, A&&... a) {
  if (level() <= Level::Debug) write(Level::Debug, ch, fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void error(std::string_view ch, fmt::format_string<A...> f, A&&... a) {
  write(Level::Error, ch, fmt::format(f, std::forward<A>(a)...));
}

}  // namespace hexloom::log
