#include "hexloom/primal/vtk_export.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
/// Run the VTK-based checker; returns its output, or "SKIP" when /usr/bin/python3 has no VTK.
std::string vtk_check(const std::string& file, int& status) {
  std::string cmd = "/usr/bin/python3 " HEXLOOM_SOURCE_DIR "/tests/primal/vtk_check.py " + file + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (p && std::fgets(buf, sizeof buf, p)) out += buf;
  int rc = p ? pclose(p) : -1;
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return status == 77 ? "SKIP" : out;
}
HexMesh sample() {
  HexMesh m = test::grid(3, 2, 2);
  test::perturb_interior(m, 0.4, 0.3, 9);
  return m;
}
}  // namespace

TEST(VtkExport, VtuHasCountsAndIsReadByVtk) {
  HexMesh m = sample();
  std::string path = (std::filesystem::temp_directory_path() / "hexloom_primal_test.vtu").string();
  write_vtk(m, path);
  std::string s = slurp(path);
  EXPECT_NE(s.find("NumberOfPoints=\"36\" NumberOfCells=\"12\""), std::string::npos);
  EXPECT_NE(s.find("Name=\"scaled_jacobian\""), std::string::npos);
  int st = 0;
  std::string out = vtk_check(path, st);
  if (out == "SKIP") GTEST_SKIP() << "no VTK python modules";
  EXPECT_EQ(st, 0) << out;
  EXPECT_NE(out.find("points 36 cells 12 hexes 12"), std::string::npos) << out;
  std::filesystem::remove(path);
}

TEST(VtkExport, LegacyVtkIsReadByVtk) {
  HexMesh m = sample();
  std::string path = (std::filesystem::temp_directory_path() / "hexloom_primal_test.vtk").string();
  write_vtk(m, path);
  EXPECT_EQ(slurp(path).rfind("# vtk DataFile Version 3.0", 0), 0u);
  int st = 0;
  std::string out = vtk_check(path, st);
  if (out == "SKIP") GTEST_SKIP() << "no VTK python modules";
  EXPECT_EQ(st, 0) << out;
  EXPECT_NE(out.find("points 36 cells 12 hexes 12"), std::string::npos) << out;
  std::filesystem::remove(path);
}

TEST(VtkExport, BadPathAndExtensionThrow) {
  HexMesh m = test::grid(1, 1, 1);
  EXPECT_THROW(write_vtk(m, "/nonexistent-dir/x.vtu"), ExportError);
  EXPECT_THROW(write_vtk(m, "mesh.obj"), ExportError);
}
