#pragma once
// Helpers shared by the journal tests.
#include <string>

#include "hexloom/core/log.hpp"
#include "hexloom/journal/session.hpp"

namespace hexloom::journal::test {

/// Silences the logger for the lifetime of the object.
struct Quiet {
  log::Sink old = log::set_sink([](log::Level, std::string_view, std::string_view) {});
  ~Quiet() { log::set_sink(old); }
};

/// Message of the error a line raises ("" when it runs).
inline std::string error_of(Session& s, const std::string& line) {
  try {
    s.execute_line(line);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace hexloom::journal::test
