#pragma once
/// @file error.hpp
/// Error channels: user/journal/I-O errors are exceptions derived from hexloom::Error;
/// expected algorithmic outcomes are a Status; programmer errors are HEXLOOM_ASSERT.
#include <stdexcept>
#include <string>

namespace hexloom {

/// Base of every user-facing error. The message names the command, the entity and what is wrong.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct GeometryError : Error { using Error::Error; };
struct MeshError : Error { using Error::Error; };
struct JournalError : Error { using Error::Error; };
struct ExodusError : Error { using Error::Error; };

/// Outcome of an algorithm that may legitimately not reach its goal.
enum class StatusCode { Ok, Degraded, Failed };
struct Status {
  StatusCode code = StatusCode::Ok;
  std::string message;
  static Status ok() { return {}; }
  static Status degraded(std::string m) { return {StatusCode::Degraded, std::move(m)}; }
  static Status failed(std::string m) { return {StatusCode::Failed, std::move(m)}; }
  [[nodiscard]] bool is_ok() const { return code == StatusCode::Ok; }
  [[nodiscard]] bool failed() const { return code == StatusCode::Failed; }
};

/// Thrown by HEXLOOM_ASSERT: a bug in hexloom, never a user error.
struct AssertionError : std::logic_error { using std::logic_error::logic_error; };

[[noreturn]] void assertion_failed(const char* expr, const char* file, int line, const std::string& msg);

}  // namespace hexloom

#define HEXLOOM_ASSERT(cond, msg) \
  do { if (!(cond)) ::hexloom::assertion_failed(#cond, __FILE__, __LINE__, (msg)); } while (0)
#define HEXLOOM_PRECONDITION(cond, msg) HEXLOOM_ASSERT(cond, msg)
