// Weave statistics of a journal's volume under chosen weave options, for measuring the special constructs on
// real surface meshes. Usage: weave_probe JOURNAL VOLUME [option=value ...]
// Options: knives=0|1 (form_knives), merges=0|1 (geometric_sheet_merges), closure=0|1 (constructive_closure),
// self_crossing=0|1 (closure_self_crossing), debug=1 (log every rejected move),
// fold=<degrees> (fold_seam_angle_deg), lookahead=<moves> (lookahead_moves). The journal's `mesh` and `export` lines are skipped; the volume's
// surfaces are meshed as `mesh volume` would. Prints the statistics of `list weave` and the head of a stall report.
#include <iostream>
#include <string>

#include "hexloom/core/log.hpp"
#include "journal_surface.hpp"
#include "hexloom/weave/weave.hpp"

using namespace hexloom;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: weave_probe JOURNAL VOLUME [knives=0|1] [merges=0|1] [closure=0|1] [self_crossing=0|1]\n";
    return 2;
  }
  const int v = std::stoi(argv[2]);
  weave::WeaveOptions o;
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    auto eq = a.find('=');
    if (eq == std::string::npos) {
      std::cerr << "bad option " << a << "\n";
      return 2;
    }
    const std::string key = a.substr(0, eq);
    const bool on = a.substr(eq + 1) == "1";
    if (key == "lookahead") {
      o.lookahead_moves = std::stoul(a.substr(eq + 1));
      continue;
    }
    if (key == "fold") {
      o.fold_seam_angle_deg = std::stod(a.substr(eq + 1));
      continue;
    }
    if (key == "knives") o.form_knives = on;
    else if (key == "merges") o.geometric_sheet_merges = on;
    else if (key == "closure") o.constructive_closure = on;
    else if (key == "self_crossing") o.closure_self_crossing = on;
    else if (key == "debug") log::set_level(on ? log::Level::Debug : log::Level::Info);
    else {
      std::cerr << "unknown option " << key << "\n";
      return 2;
    }
  }
  QuadMesh qm;
  try {
    qm = bench::journal_volume_surface(argv[1], v);
  } catch (const std::runtime_error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  weave::WeaveResult wr = weave::weave(qm, o);
  std::cout << "quads " << qm.num_quads() << "\n" << (wr.complete ? "complete" : "stalled") << "\nfront faces "
            << wr.front_faces << "\n" << weave::to_string(wr.stats);
  if (!wr.complete) std::cout << wr.report.substr(0, 400) << "\n";
  return 0;
}
