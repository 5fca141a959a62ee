#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures/structured.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/io/exodus.hpp"

using namespace hexloom;
namespace fs = std::filesystem;

namespace {
io::ExodusModel two_hex_model() {
  HexMesh m = fixtures::structured_block(2, 1, 1);
  io::ExodusModel ex;
  ex.title = "two hexes";
  for (const Vec3& p : m.positions()) ex.coords.push_back(p);
  io::ExodusBlock b;
  b.id = 7;
  b.name = "a_rather_long_block_name_that_is_longer_than_thirty_two_characters";
  b.elem_type = "HEX8";
  for (const Hex& h : m.hexes())
    for (NodeId n : h) b.conn.push_back(n.v + 1);
  ex.blocks.push_back(b);
  ex.node_sets.push_back({3, "left", {1, 4, 7, 10}});
  ex.side_sets.push_back({4, "right", {2, 2}, {2, 6}});
  ex.qa.push_back({"hexloom", "test", "01/01/2026", "00:00:00"});
  ex.info.push_back("an info record");
  for (std::size_t i = 0; i < ex.coords.size(); ++i) ex.node_map.push_back(static_cast<std::int64_t>(100 + i));
  ex.elem_map = {11, 12};
  return ex;
}
fs::path tmpdir() {
  fs::path d = fs::temp_directory_path() / ("hexloom_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Exodus, RoundTripKeepsEverything) {
  auto ex = two_hex_model();
  fs::path f = tmpdir() / "rt.e";
  fs::remove(f);
  io::write_exodus(ex, f.string(), false);
  io::ExodusModel r = io::read_exodus(f.string());
  EXPECT_EQ(r.title, "two hexes");
  ASSERT_EQ(r.coords.size(), ex.coords.size());
  EXPECT_EQ(r.coords[5], ex.coords[5]);
  ASSERT_EQ(r.blocks.size(), 1u);
  EXPECT_EQ(r.blocks[0].id, 7);
  EXPECT_EQ(r.blocks[0].name, ex.blocks[0].name);  // 80-character names, not truncated at 32
  EXPECT_EQ(r.blocks[0].elem_type, "HEX8");
  EXPECT_EQ(r.blocks[0].conn, ex.blocks[0].conn);
  ASSERT_EQ(r.node_sets.size(), 1u);
  EXPECT_EQ(r.node_sets[0].nodes, ex.node_sets[0].nodes);
  EXPECT_EQ(r.node_sets[0].name, "left");
  ASSERT_EQ(r.side_sets.size(), 1u);
  EXPECT_EQ(r.side_sets[0].sides, ex.side_sets[0].sides);
  EXPECT_EQ(r.node_map, ex.node_map);
  EXPECT_EQ(r.elem_map, ex.elem_map);
  ASSERT_EQ(r.qa.size(), 1u);
  EXPECT_EQ(r.qa[0][0], "hexloom");
  ASSERT_EQ(r.info.size(), 1u);
  EXPECT_EQ(r.info[0], "an info record");
}

TEST(Exodus, RefusesToOverwriteWithoutFlagAndLeavesFileIntact) {
  auto ex = two_hex_model();
  fs::path f = tmpdir() / "keep.e";
  { std::ofstream(f) << "precious"; }
  EXPECT_THROW(io::write_exodus(ex, f.string(), false), ExodusError);
  std::ifstream in(f);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "precious");
  io::write_exodus(ex, f.string(), true);
  EXPECT_EQ(io::read_exodus(f.string()).blocks.size(), 1u);
}

TEST(Exodus, MissingDirectoryIsAnErrorAndNoTemporaryFileRemains) {
  auto ex = two_hex_model();
  EXPECT_THROW(io::write_exodus(ex, "/nonexistent_dir_hexloom/x.e", true), ExodusError);
  fs::path d = tmpdir();
  for (auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos);
}

TEST(Exodus, ReadingGarbageThrows) {
  fs::path f = tmpdir() / "garbage.e";
  { std::ofstream(f) << "not a netcdf file"; }
  EXPECT_THROW(io::read_exodus(f.string()), ExodusError);
}
