// The weave's cost per hex on unstructured fronts against the structured brick (issue 16): paved unit spheres and
// paved cylinders (radius 1, height 2) at sizes giving about 1e3, 1e4 and 1e5 hexes, and woven bricks of about the
// same hex counts, each woven once with the options `mesh volume` uses (no STC, the time budget of 20 s + 2 ms per
// quad). Prints one row per case: quads, how the weave ended, hexes (woven + closed), moves and rejected moves,
// the CPU seconds of weave() (the process's, phase "weave") and of its moves (phase "weave/moves"; the rest is the
// closure with its retries and building the hexes) (closure and its retries, building the hexes),
// the CPU microseconds per hex and their ratio to the brick of the same order.
// usage: unstructured_weave [sphere|cylinder|all] [largest order of hexes: 3, 4 or 5 (default 4)]
//        unstructured_weave sphere|cylinder SIZE [nocache|verify]   (one case, no brick; without the cache of
//        lookaheads, or with every lookahead the cache skips run as well and the disagreements counted)
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "hexloom/core/log.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"
#include "journal_surface.hpp"

using namespace hexloom;

namespace {

struct Row {
  std::string shape;
  double size = 0;
  std::size_t quads = 0, hexes = 0, closure_hexes = 0, moves = 0, rejected = 0, cached = 0, disagreements = 0;
  bool complete = false;
  double cpu = 0, moves_cpu = 0;
};

Row run(const std::string& shape, double size, const QuadMesh& q, const std::string& mode = "") {
  weave::WeaveOptions o;
  o.cache_lookaheads = mode != "nocache";
  o.verify_lookahead_cache = mode == "verify";
  o.build_stc = false;
  o.max_seconds = std::max(1.0, 20.0 + 2e-3 * static_cast<double>(q.num_quads()));
  phases::reset();
  weave::WeaveResult r = weave::weave(q, o);
  Row row;
  for (const phases::Row& p : phases::table()) {
    if (p.name == "weave") row.cpu = p.cpu_seconds;
    if (p.name == "weave/moves") row.moves_cpu = p.cpu_seconds;
  }
  row.shape = shape;
  row.size = size;
  row.quads = q.num_quads();
  row.complete = r.complete;
  row.hexes = r.stats.hexes;
  row.closure_hexes = r.stats.closure_hexes;
  row.moves = r.stats.moves;
  row.rejected = r.stats.rejected_moves;
  row.cached = r.stats.cached_lookaheads;
  row.disagreements = r.stats.lookahead_cache_disagreements;
  return row;
}

QuadMesh paved(const std::string& shape, double size, const std::filesystem::path& dir) {
  const auto path = dir / (shape + ".jou");
  std::ofstream j(path);
  if (shape == "sphere") j << "sphere radius 1\n";
  else j << "cylinder height 2 radius 1\n";
  j << "volume 1 size " << size << "\nsurface all scheme pave\n";
  j.close();
  return bench::journal_volume_surface(path.string(), 1);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  const std::string arg2 = argc > 2 ? argv[2] : "4";
  log::set_level(log::Level::Error);
  const auto dir = std::filesystem::temp_directory_path() / ("unstructured_weave." + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  if (arg2.find('.') != std::string::npos) {
    const Row r = run(which, std::stod(arg2), paved(which, std::stod(arg2), dir), argc > 3 ? argv[3] : "");
    std::filesystem::remove_all(dir);
    std::printf("%s %g: %zu quads, %s, %zu hexes (%zu closed), %zu moves, %zu rejected, %zu lookaheads from the "
                "cache (%zu disagreements), %.3f CPU s (moves %.3f)\n",
                which.c_str(), r.size, r.quads, r.complete ? "complete" : "stalled", r.hexes, r.closure_hexes, r.moves,
                r.rejected, r.cached, r.disagreements, r.cpu, r.moves_cpu);
    return 0;
  }
  const int order = std::stoi(arg2);
  // sizes: hexes ~ volume / size^3 (sphere 4.19, cylinder 6.28), for 1e3, 1e4, 1e5
  const std::vector<double> sphere_sizes{0.16, 0.075, 0.035}, cylinder_sizes{0.185, 0.086, 0.04};
  const std::vector<int> brick_n{10, 22, 46};
  std::vector<Row> rows, bricks;
  for (int k = 0; k < order - 2 && k < 3; ++k) {
    const int n = brick_n[static_cast<std::size_t>(k)];
    bricks.push_back(run("brick", n, weave::brick_surface(n, n, n)));
    if (which == "all" || which == "sphere") rows.push_back(run("sphere", sphere_sizes[k], paved("sphere", sphere_sizes[k], dir)));
    if (which == "all" || which == "cylinder")
      rows.push_back(run("cylinder", cylinder_sizes[k], paved("cylinder", cylinder_sizes[k], dir)));
  }
  std::filesystem::remove_all(dir);
  std::printf("%-9s %7s %7s %-9s %8s %8s %8s %8s %9s %9s %9s %8s\n", "shape", "size", "quads", "weave", "hexes",
              "closed", "moves", "rejected", "cpu_s", "moves_s", "us/hex", "x brick");
  auto print = [&](const Row& r, double ref) {
    const double per = 1e6 * r.cpu / static_cast<double>(std::max<std::size_t>(r.hexes, 1));
    std::printf("%-9s %7.3g %7zu %-9s %8zu %8zu %8zu %8zu %9.3f %9.3f %9.1f %8.1f\n", r.shape.c_str(), r.size, r.quads,
                r.complete ? "complete" : "stalled", r.hexes, r.closure_hexes, r.moves, r.rejected, r.cpu, r.moves_cpu,
                per, ref > 0 ? per / ref : 0.0);
  };
  for (std::size_t k = 0; k < bricks.size(); ++k) {
    const Row& b = bricks[k];
    const double ref = 1e6 * b.cpu / static_cast<double>(std::max<std::size_t>(b.hexes, 1));
    print(b, ref);
    for (const Row& r : rows)
      if ((r.shape == "sphere" && r.size == sphere_sizes[k]) || (r.shape == "cylinder" && r.size == cylinder_sizes[k]))
        print(r, ref);
  }
  return 0;
}
