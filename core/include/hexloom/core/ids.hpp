#pragma once
/// @file ids.hpp
/// Strong integer ids (one type per entity kind) and containers indexed only by their own id type.
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>
#include <vector>

namespace hexloom {

/// A typed index. `Tag` supplies `static constexpr const char* prefix`.
template <class Tag>
struct Id {
  static constexpr std::uint32_t kInvalid = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t v = kInvalid;

  constexpr Id() = default;
  constexpr explicit Id(std::uint32_t value) : v(value) {}
  constexpr explicit Id(std::size_t value) : v(static_cast<std::uint32_t>(value)) {}
  constexpr explicit Id(int value) : v(static_cast<std::uint32_t>(value)) {}
  /// @return true unless this is the sentinel.
  [[nodiscard]] constexpr bool valid() const { return v != kInvalid; }
  /// @return the index as size_t, for container access.
  [[nodiscard]] constexpr std::size_t idx() const { return v; }
  friend constexpr auto operator<=>(Id, Id) = default;
  friend std::ostream& operator<<(std::ostream& os, Id id) {
    if (!id.valid()) return os << Tag::prefix << "-";
    return os << Tag::prefix << id.v;
  }
};

struct NodeTag { static constexpr const char* prefix = "n"; };
struct QuadTag { static constexpr const char* prefix = "q"; };
struct HexTag { static constexpr const char* prefix = "h"; };
struct EdgeTag { static constexpr const char* prefix = "e"; };

using NodeId = Id<NodeTag>;
using QuadId = Id<QuadTag>;
using HexId = Id<HexTag>;
using EdgeId = Id<EdgeTag>;

/// A vector indexed only by `IdT` (no raw integer indexing).
template <class IdT, class T>
class IdVector {
 public:
  IdVector() = default;
  explicit IdVector(std::size_t n, const T& init = T()) : data_(n, init) {}
  T& operator[](IdT id) { return data_[id.idx()]; }
  const T& operator[](IdT id) const { return data_[id.idx()]; }
  T& operator[](std::size_t) = delete;
  IdT push_back(T value) {
    data_.push_back(std::move(value));
    return IdT(data_.size() - 1);
  }
  [[nodiscard]] std::size_t size() const { return data_.size(); }
  [[nodiscard]] bool empty() const { return data_.empty(); }
  void resize(std::size_t n, const T& init = T()) { data_.resize(n, init); }
  void reserve(std::size_t n) { data_.reserve(n); }
  void clear() { data_.clear(); }
  auto begin() { return data_.begin(); }
  auto end() { return data_.end(); }
  auto begin() const { return data_.begin(); }
  auto end() const { return data_.end(); }
  std::vector<T>& raw() { return data_; }
  const std::vector<T>& raw() const { return data_; }

 private:
  std::vector<T> data_;
};

/// Range of ids 0..n-1, for `for (NodeId n : id_range<NodeId>(count))`.
template <class IdT>
struct IdRange {
  std::uint32_t n;
  struct It {
    std::uint32_t i;
    IdT operator*() const { return IdT(i); }
    It& operator++() { ++i; return *this; }
    bool operator!=(const It& o) const { return i != o.i; }
  };
  It begin() const { return {0}; }
  It end() const { return {n}; }
};
template <class IdT>
IdRange<IdT> id_range(std::size_t n) { return {static_cast<std::uint32_t>(n)}; }

}  // namespace hexloom

template <class Tag>
struct std::hash<hexloom::Id<Tag>> {
  std::size_t operator()(hexloom::Id<Tag> id) const noexcept { return std::hash<std::uint32_t>()(id.v); }
};
