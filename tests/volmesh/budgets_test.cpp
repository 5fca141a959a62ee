// Budgets of the long phases of `mesh volume` (issue 16 item 4): a tiny budget must stop the weave, the closure
// searches and the untangler with a message that names the volume, what ran out and the journal setting that
// changes it; progress lines name the volume and the phase. No timed assertion: a budget of 1e-9 of the default
// runs out at the first check on any machine.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexloom/core/log.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"

using namespace hexloom;
using volmesh::VolumeScheme;

namespace {

/// A woven 4 x 4 x 4 brick (64 quads a side), its messages and log lines.
struct WovenBrick {
  geom::Model model;
  ModelMesh mesh;
  surfmesh::MeshSpecs specs;
  volmesh::Options opts;
  std::vector<std::string> messages, log_lines;
  int v = 0;
  WovenBrick() {
    v = model.brick(4, 4, 4);
    specs.volumes[v].intervals = 4;
    opts.on_message = [this](const volmesh::Message& m) { messages.push_back(m.text); };
  }
  volmesh::Result run() {
    auto old = log::set_sink([this](log::Level, std::string_view ch, std::string_view m) {
      log_lines.push_back(std::string(ch) + "|" + std::string(m));
    });
    volmesh::Result r = volmesh::mesh_volumes(model, mesh, specs, {volmesh::VolumeRequest{v, VolumeScheme::Weave}}, opts);
    log::set_sink(old);
    return r;
  }
  [[nodiscard]] bool said(const std::string& text) const {
    for (const auto& m : messages)
      if (m.find(text) != std::string::npos) return true;
    return false;
  }
  [[nodiscard]] bool logged(const std::string& text) const {
    for (const auto& m : log_lines)
      if (m.find(text) != std::string::npos) return true;
    return false;
  }
  [[nodiscard]] std::string all() const {
    std::string s;
    for (const auto& m : messages) s += m + "\n";
    for (const auto& m : log_lines) s += m + "\n";
    return s;
  }
};

}  // namespace

TEST(Budgets, TinyWeaveAndClosureBudgetsStopTheWeaveWithMessagesNamingTheSettings) {
  WovenBrick b;
  b.opts.budgets.weave = 1e-9;    // one move (the time budget has a floor of 1 s)
  b.opts.budgets.closure = 1e-9;  // one surface per cavity: the constructive closure cannot close the front
  b.opts.fill.after_stall = false;
  b.opts.retry.structured_faces = false;
  volmesh::Result r = b.run();
  ASSERT_FALSE(r.ok());
  const std::string& err = r.volumes[0].report.error;
  EXPECT_NE(err.find("volume 1: whisker weaving stalled"), std::string::npos) << err;
  EXPECT_NE(err.find("the weave stopped at its budget: the move budget ran out (1 moves)"), std::string::npos) << err;
  EXPECT_NE(err.find("'set budget weave 4e-09'"), std::string::npos) << err;
  EXPECT_NE(err.find("left open when the constructive closure's search ran out of its budget (1 surfaces per cavity)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("'set budget closure 4e-09'"), std::string::npos) << err;
  EXPECT_TRUE(b.said("volume 1: the weave stopped at its budget: the move budget ran out")) << b.all();
  // nothing was kept; the surface mesh is still the closed one the call made
  EXPECT_FALSE(b.mesh.volume_hexes.count(b.v));
  std::vector<NodeId> l2g;
  EXPECT_TRUE(check_valid(surfmesh::volume_boundary_quads(b.model, b.mesh, b.v, l2g), true).empty());
}

TEST(Budgets, DefaultBudgetsDoNotStopTheBrick) {
  WovenBrick b;
  volmesh::Result r = b.run();
  ASSERT_TRUE(r.ok()) << r.volumes[0].report.error;
  EXPECT_FALSE(b.said("budget")) << b.all();
  EXPECT_EQ(b.mesh.volume_hexes.at(b.v).size(), 64u);
}

TEST(Budgets, TinyUntangleBudgetStopsTheUntanglerWithAMessage) {
  // one move and the closure's nested sheets: the placement leaves inverted hexes, which the untangler must fix;
  // with 1e-9 of its budget it stops before its first pass and says so
  WovenBrick b;
  b.opts.budgets.weave = 1e-9;
  b.opts.budgets.untangle = 1e-9;
  b.opts.fill.after_stall = false;
  b.opts.keep_invalid_mesh = true;  // whatever the rest makes of it, the message is what is tested
  volmesh::Result r = b.run();
  EXPECT_TRUE(b.said("volume 1: untangling stopped at its time budget")) << b.all();
  EXPECT_TRUE(b.said("'set budget untangle 4e-09' gives it 4 times as long")) << b.all();
  EXPECT_TRUE(b.logged("stopped at the time budget")) << b.all();
  if (r.ok()) {
    std::vector<NodeId> l2g;
    const QuadMesh qm = surfmesh::volume_boundary_quads(b.model, b.mesh, b.v, l2g);
    EXPECT_TRUE(check_valid(qm, true).empty());
    EXPECT_EQ(b.mesh.volume_hexes.at(b.v).size(), r.volumes[0].report.hexes);
  }
}

TEST(Budgets, ProgressLinesNameTheVolumeAndThePhase) {
  phases::set_progress_interval(0);  // a line at every check
  WovenBrick b;
  b.opts.budgets.weave = 1e-9;  // the untangler runs too (see above)
  volmesh::Result r = b.run();
  phases::set_progress_interval(5);
  ASSERT_TRUE(r.ok()) << r.volumes[0].report.error;
  EXPECT_TRUE(b.logged("progress|volume 1: weave: 0 moves (0 rejected), 0 hexes, 96 faces on the front")) << b.all();
  EXPECT_TRUE(b.logged("progress|volume 1: untangle: pass ")) << b.all();
  EXPECT_TRUE(phases::context().empty());  // the volume's context ends with the call
}
