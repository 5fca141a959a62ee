#include "hexloom/core/error.hpp"

#include <fmt/format.h>

namespace hexloom {
void assertion_failed(const char* expr, const char* file, int line, const std::string& msg) {
  throw AssertionError(fmt::format("internal error: {} ({}:{}): {}", msg, file, line, expr));
}
}  // namespace hexloom
