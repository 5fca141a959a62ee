// Journals written in the style of real users' CUBIT journals (tests/journal/real/*.jou), run unchanged through the
// CLI in a scratch directory. Each journal states what its Exodus file must hold in a comment line that CUBIT
// ignores:
//   ## expect: volume=<v, area in 2-D> blocks=<n> nodesets=<n> sidesets=<n> [min_sj=<s>]
//            [elem=<HEX8|HEX20|TETRA|QUAD4...>, the type as written in the file] [points=<n>, SPHERE blocks]
// The file is read back and checked in the project (fixtures/exodus_checks.hpp: counts, validity, closed boundary,
// sides outward, volume within 1 %), then by the outside checkers exo_check.py, exo_meshio_check.py (meshio's reader)
// and exo_ncdump_check.sh (ncdump and awk), hexcheck.py for all-hex files and quadcheck.py for 2-D ones, when
// they are present.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

namespace fs = std::filesystem;

namespace {

fs::path real_dir() { return fs::path(HEXLOOM_SOURCE_DIR) / "tests" / "journal" / "real"; }

std::vector<std::string> journal_names() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(real_dir()))
    if (e.path().extension() == ".jou") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// `## expect-set: sideset|nodeset|block <id> x|y|z=<v>`: every node of the set lies on that plane (a side set on the
/// wrong face, the failure that wrong ids give, is caught here).
struct SetOnPlane {
  bool side = false;
  bool block = false;  ///< `block <id>`: every node of the block (point blocks)
  int id = 0;
  int axis = 0;
  double value = 0;
};

struct Expect {
  std::map<std::string, std::string> kv;
  std::vector<SetOnPlane> sets;
  std::string exodus;  ///< the file the journal exports (its last `export mesh "<name>"`)
};

Expect read_expect(const fs::path& jou) {
  Expect e;
  std::ifstream in(jou);
  std::string line;
  const std::regex exp_re(R"(^##\s*expect:\s*(.*)$)"), kv_re(R"((\w+)=(\S+))"),
      set_re(R"(^##\s*expect-set:\s*(sideset|nodeset|block)\s+(\d+)\s+([xyz])=(\S+)\s*$)"),
      export_re(R"re(^\s*export\s+mesh\s+["']([^"']+)["'])re", std::regex::icase);
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, set_re)) {
      e.sets.push_back({m[1] == "sideset", m[1] == "block", std::stoi(m[2]), m[3].str()[0] - 'x', std::stod(m[4])});
    } else if (std::regex_match(line, m, exp_re)) {
      std::string rest = m[1];
      for (std::sregex_iterator it(rest.begin(), rest.end(), kv_re), end; it != end; ++it) e.kv[(*it)[1]] = (*it)[2];
    } else if (std::regex_search(line, m, export_re)) {
      e.exodus = m[1];
    }
  }
  return e;
}

class RealJournal : public ::testing::TestWithParam<std::string> {};

TEST(RealJournals, TheCorpusIsThere) {
  // the issues ask for twenty journals of the first kind and fifteen of the second; this directory holds the newer
  // ones (the others are in tests/journal/user, fe and journals)
  EXPECT_GE(journal_names().size(), 4u);
  for (const std::string& n : journal_names()) {
    const Expect e = read_expect(real_dir() / (n + ".jou"));
    EXPECT_FALSE(e.exodus.empty()) << n << ": the journal exports no mesh";
    for (const char* k : {"volume", "blocks", "nodesets", "sidesets"})
      EXPECT_TRUE(e.kv.count(k)) << n << ": its '## expect:' line has no " << k;
  }
}

TEST_P(RealJournal, RunsUnchangedAndItsExodusFilePassesTheChecks) {
  const std::string name = GetParam();
  const fs::path src = real_dir() / (name + ".jou");
  const Expect e = read_expect(src);
  ASSERT_FALSE(e.exodus.empty());
  const fs::path dir = fs::temp_directory_path() / ("hexloom_real_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path jou = dir / src.filename(), exo = dir / e.exodus;
  fs::copy_file(src, jou);
  const auto r = hexloom::test::run_command("cd " + dir.string() + " && " + std::string(HEXLOOM_EXE) + " " + jou.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  ASSERT_TRUE(fs::exists(exo)) << r.out;
  const std::string elem = e.kv.count("elem") ? e.kv.at("elem") : "HEX8";
  const bool hexes = elem.rfind("HEX", 0) == 0;
  const double volume = std::stod(e.kv.at("volume"));
  hexloom::test::ExodusExpect want;
  want.blocks = std::stoul(e.kv.at("blocks"));
  want.node_sets = std::stoul(e.kv.at("nodesets"));
  want.side_sets = std::stoul(e.kv.at("sidesets"));
  want.min_sj = e.kv.count("min_sj") ? std::stod(e.kv.at("min_sj")) : 0.2;
  if (hexes) want.volume = volume;
  want.rel_tol = 0.01;  // faceted arcs and circles
  const auto facts = hexloom::test::expect_valid_exodus(exo, want);
  // `points=<n>`: n blocks of point elements (SPHERE: vertices and nodes); every other block is of type `elem`
  std::size_t points = 0;
  for (const auto& b : facts.model.blocks) {
    if (b.elem_type == "SPHERE") {
      ++points;
      EXPECT_EQ(b.nodes_per_elem, 1) << "block " << b.id;
      continue;
    }
    EXPECT_EQ(b.elem_type, elem) << "block " << b.id;
  }
  EXPECT_EQ(points, e.kv.count("points") ? std::stoul(e.kv.at("points")) : 0u) << "SPHERE blocks";
  if (!hexes && elem.rfind("TETRA", 0) == 0) EXPECT_NEAR(facts.tet_volume, volume, 0.01 * volume);
  if (elem.rfind("QUAD", 0) == 0 || elem.rfind("SHELL", 0) == 0) {
    // 2-D files: `volume` is the area of the quads (each split at a diagonal into two triangles)
    double area = 0;
    for (const auto& b : facts.model.blocks)
      for (std::size_t k = 0; k < b.num_elems(); ++k) {
        const std::int64_t* c = &b.conn[k * b.nodes_per_elem];
        const auto& x = facts.model.coords;
        area += 0.5 * norm(cross(x[c[2] - 1] - x[c[0] - 1], x[c[3] - 1] - x[c[1] - 1]));
      }
    EXPECT_NEAR(area, volume, 0.01 * volume) << "area of the quads";
  }
  // sets on the planes the journal's author meant
  const hexloom::io::ExodusModel& m = facts.model;
  // element k (1-based, file order) of the blocks
  std::vector<std::pair<const hexloom::io::ExodusBlock*, std::size_t>> at;
  for (const auto& b : m.blocks)
    for (std::size_t k = 0; k < b.num_elems(); ++k) at.push_back({&b, k});
  for (const SetOnPlane& sp : e.sets) {
    std::vector<std::int64_t> nodes;
    if (sp.block) {
      const auto it = std::find_if(m.blocks.begin(), m.blocks.end(), [&](const auto& x) { return x.id == sp.id; });
      ASSERT_NE(it, m.blocks.end()) << "block " << sp.id;
      nodes = it->conn;
    } else if (sp.side) {
      const auto it = std::find_if(m.side_sets.begin(), m.side_sets.end(), [&](const auto& x) { return x.id == sp.id; });
      ASSERT_NE(it, m.side_sets.end()) << "side set " << sp.id;
      for (std::size_t i = 0; i < it->elems.size(); ++i) {
        const auto [b, k] = at.at(static_cast<std::size_t>(it->elems[i] - 1));
        const std::int64_t* c = &b->conn[k * b->nodes_per_elem];
        ASSERT_EQ(b->elem_type.rfind("HEX", 0), 0u) << "expect-set checks hex side sets";
        for (int f : hexloom::hexdesc::face_nodes[it->sides[i] - 1]) nodes.push_back(c[f]);
      }
    } else {
      const auto it = std::find_if(m.node_sets.begin(), m.node_sets.end(), [&](const auto& x) { return x.id == sp.id; });
      ASSERT_NE(it, m.node_sets.end()) << "node set " << sp.id;
      nodes = it->nodes;
    }
    EXPECT_FALSE(nodes.empty());
    std::size_t off = 0;
    for (std::int64_t n : nodes) off += std::abs(m.coords[n - 1][sp.axis] - sp.value) > 1e-9 * (1 + std::abs(sp.value));
    EXPECT_EQ(off, 0u) << (sp.block ? "block " : sp.side ? "side set " : "node set ") << sp.id << ": nodes off the plane "
                       << static_cast<char>('x' + sp.axis) << " = " << sp.value;
  }
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string());
  hexloom::test::outside_check_readers(exo.string());
  if (elem.rfind("QUAD", 0) == 0) outside_check("quadcheck.py", exo.string() + " --min-sj 0.2");
  if (elem == "HEX8")
    outside_check("hexcheck.py", exo.string() + " --volume " + std::to_string(volume) + " --rel-tol 0.01");
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, RealJournal, ::testing::ValuesIn(journal_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
