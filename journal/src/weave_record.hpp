#pragma once
// Internal: what a session keeps of a weave, for `list weave` and `draw sheet`.
#include <string>

#include "hexloom/journal/session.hpp"
#include "hexloom/weave/weave.hpp"

namespace hexloom::journal {
struct Session::WeaveRecord {
  weave::WeaveStats stats;
  bool complete = false;
  std::string report;
  weave::Stc stc;
};
}  // namespace hexloom::journal
