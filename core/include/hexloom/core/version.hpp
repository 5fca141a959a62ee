#pragma once
namespace hexloom {
inline constexpr const char* kVersion = "0.1.0";
}
