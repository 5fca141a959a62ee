#include <gtest/gtest.h>

#include <sstream>

#include "hexloom/core/error.hpp"
#include "hexloom/core/ids.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/vec3.hpp"

using namespace hexloom;

TEST(Ids, DefaultIsInvalidAndPrintsPrefix) {
  NodeId n;
  EXPECT_FALSE(n.valid());
  std::ostringstream os;
  os << NodeId(12) << " " << HexId(3) << " " << n;
  EXPECT_EQ(os.str(), "n12 h3 n-");
}

TEST(Ids, IdVectorIndexedByOwnType) {
  IdVector<QuadId, int> v;
  QuadId a = v.push_back(5), b = v.push_back(7);
  EXPECT_EQ(v[a], 5);
  EXPECT_EQ(v[b], 7);
  EXPECT_EQ(b.v, 1u);
  static_assert(!std::is_invocable_v<decltype(&IdVector<QuadId, int>::size), int>);
}

TEST(Vec3, CrossAndNorm) {
  Vec3 x{1, 0, 0}, y{0, 1, 0};
  EXPECT_EQ(cross(x, y), (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(norm(Vec3{3, 4, 0}), 5.0);
  BBox b;
  EXPECT_TRUE(b.empty());
  b.add({-1, -2, -3});
  b.add({1, 2, 3});
  EXPECT_EQ(b.center(), (Vec3{0, 0, 0}));
}

TEST(Log, CaptureSinkReceivesMessagesAboveLevel) {
  std::vector<std::string> got;
  auto old = log::set_sink([&](log::Level, std::string_view, std::string_view m) { got.emplace_back(m); });
  log::set_level(log::Level::Warning);
  log::info("t", "hidden {}", 1);
  log::warn("t", "shown {}", 2);
  log::set_level(log::Level::Info);
  log::set_sink(old);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], "shown 2");
}

TEST(Assert, ThrowsAssertionError) {
  EXPECT_THROW(HEXLOOM_ASSERT(1 == 2, "math"), AssertionError);
}
