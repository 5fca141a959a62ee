// Quad quality of a Gmsh mesh of one of the comparison faces (bench/surfmesh/gmsh_compare.sh).
//
// Usage: surfmesh_gmsh_quality <case> <mesh.msh>
// Reads Gmsh's ASCII .msh (format 2.2 or 4.1), keeps the quads whose nodes all lie on the case's face,
// and measures each quad's scaled Jacobian about the face's analytic normal at the quad centre, with
// the same function hexloom's own surface_quality() uses (surfmesh::quad_scaled_jacobian_about), so
// both sides of the comparison are measured alike. Gmsh may orient the face the other way; the sign
// is then flipped for the whole face.
// Prints one CSV line: quads,min_sj,mean_sj,triangles,irregular (irregular: interior nodes of the
// face with valence != 4, boundary nodes are those on an edge used by one quad).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "hexloom/surfmesh/surface_quality.hpp"

using hexloom::Vec3;

namespace {

struct Msh {
  std::unordered_map<long, Vec3> nodes;
  std::vector<std::array<long, 4>> quads;
  std::size_t triangles = 0;
};

bool fail(const std::string& what) {
  std::fprintf(stderr, "surfmesh_gmsh_quality: %s\n", what.c_str());
  return false;
}

/// $Nodes / $Elements of format 2.2: one line per node / element.
bool read_v2(std::istream& in, Msh& m, const std::string& section) {
  std::size_t n = 0;
  in >> n;
  if (section == "$Nodes") {
    for (std::size_t k = 0; k < n; ++k) {
      long id;
      Vec3 p;
      in >> id >> p.x >> p.y >> p.z;
      m.nodes[id] = p;
    }
    return static_cast<bool>(in);
  }
  std::string line;
  std::getline(in, line);
  for (std::size_t k = 0; k < n && std::getline(in, line); ++k) {
    std::istringstream ls(line);
    long id, type, ntags;
    ls >> id >> type >> ntags;
    for (long t = 0; t < ntags; ++t) ls >> id;
    if (type == 3) {
      std::array<long, 4> q;
      ls >> q[0] >> q[1] >> q[2] >> q[3];
      m.quads.push_back(q);
    } else if (type == 2) {
      ++m.triangles;
    }
  }
  return static_cast<bool>(in);
}

/// $Nodes / $Elements of format 4.1: entity blocks.
bool read_v4(std::istream& in, Msh& m, const std::string& section) {
  std::size_t blocks = 0, total = 0;
  long lo, hi;
  in >> blocks >> total >> lo >> hi;
  for (std::size_t b = 0; b < blocks && in; ++b) {
    int dim, tag, kind;
    std::size_t n;
    in >> dim >> tag >> kind >> n;
    if (section == "$Nodes") {  // kind = parametric flag
      std::vector<long> ids(n);
      for (auto& id : ids) in >> id;
      for (std::size_t k = 0; k < n; ++k) {
        Vec3 p;
        in >> p.x >> p.y >> p.z;
        if (kind) {
          double t;
          for (int d = 0; d < dim; ++d) in >> t;
        }
        m.nodes[ids[k]] = p;
      }
    } else {  // kind = element type
      const int nn = kind == 3 ? 4 : kind == 2 ? 3 : kind == 1 ? 2 : kind == 15 ? 1 : -1;
      if (nn < 0) return fail("unsupported element type " + std::to_string(kind));
      for (std::size_t k = 0; k < n; ++k) {
        long id, v[4] = {0, 0, 0, 0};
        in >> id;
        for (int j = 0; j < nn; ++j) in >> v[j];
        if (kind == 3) m.quads.push_back({v[0], v[1], v[2], v[3]});
        if (kind == 2) ++m.triangles;
      }
    }
  }
  return static_cast<bool>(in);
}

bool read_msh(const std::string& path, Msh& m) {
  std::ifstream in(path);
  if (!in) return fail("cannot open " + path);
  std::string tok;
  double version = 0;
  while (in >> tok) {
    if (tok == "$MeshFormat") {
      int binary, dsize;
      in >> version >> binary >> dsize;
      if (binary) return fail("binary .msh is not supported (write with -format msh22 or msh41)");
    } else if (tok == "$Nodes" || tok == "$Elements") {
      if (version == 0) return fail("no $MeshFormat before " + tok);
      if (!(version < 3 ? read_v2(in, m, tok) : read_v4(in, m, tok))) return fail("bad " + tok + " section");
    }
  }
  return true;
}

struct Face {
  std::function<bool(const Vec3&)> keep;
  std::function<Vec3(const Vec3&)> normal;
};

const std::map<std::string, Face>& faces() {
  static const std::map<std::string, Face> f{
      {"plate_3_holes", {[](const Vec3&) { return true; }, [](const Vec3&) { return Vec3{0, 0, 1}; }}},
      {"disk", {[](const Vec3&) { return true; }, [](const Vec3&) { return Vec3{0, 0, 1}; }}},
      {"cylinder_side",
       {[](const Vec3& p) { return std::abs(std::hypot(p.x, p.y) - 2) < 1e-6; },
        [](const Vec3& p) { return hexloom::normalized(Vec3{p.x, p.y, 0}); }}},
      {"hemisphere",
       {[](const Vec3& p) { return std::abs(hexloom::norm(p) - 3) < 1e-6 && p.z > -1e-9; },
        [](const Vec3& p) { return hexloom::normalized(p); }}},
      {"sphere",
       {[](const Vec3& p) { return std::abs(hexloom::norm(p) - 3) < 1e-6; },
        [](const Vec3& p) { return hexloom::normalized(p); }}},
      {"torus",
       {[](const Vec3&) { return true; },
        [](const Vec3& p) {
          const Vec3 c = hexloom::normalized(Vec3{p.x, p.y, 0}) * 5.0;
          return hexloom::normalized(p - c);
        }}},
  };
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || !faces().count(argv[1])) {
    std::fprintf(stderr, "usage: surfmesh_gmsh_quality <case> <mesh.msh>; cases:");
    for (const auto& [name, f] : faces()) std::fprintf(stderr, " %s", name.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const Face& face = faces().at(argv[1]);
  Msh m;
  if (!read_msh(argv[2], m)) return 1;
  std::vector<std::array<Vec3, 4>> sel;
  std::vector<std::array<long, 4>> sel_ids;
  for (const auto& q : m.quads) {
    std::array<Vec3, 4> p;
    bool ok = true;
    for (int k = 0; k < 4 && ok; ++k) {
      auto it = m.nodes.find(q[k]);
      if (it == m.nodes.end()) {
        fail("quad with an unknown node " + std::to_string(q[k]));
        return 1;
      }
      p[k] = it->second;
      ok = face.keep(p[k]);
    }
    if (ok) sel.push_back(p), sel_ids.push_back(q);
  }
  if (sel.empty()) {
    fail("no quad on the face");
    return 1;
  }
  std::vector<double> sj;
  double sum = 0;
  for (const auto& p : sel) {
    const Vec3 c = (p[0] + p[1] + p[2] + p[3]) * 0.25;
    sj.push_back(hexloom::surfmesh::quad_scaled_jacobian_about(p, face.normal(c)));
    sum += sj.back();
  }
  const double sign = sum < 0 ? -1.0 : 1.0;
  double mn = 1e300, mean = 0;
  for (double s : sj) mn = std::min(mn, sign * s), mean += sign * s;
  mean /= static_cast<double>(sj.size());
  // irregular interior nodes
  std::map<std::pair<long, long>, int> edge_use;
  std::unordered_map<long, int> valence;
  for (const auto& q : sel_ids)
    for (int k = 0; k < 4; ++k) {
      long a = q[k], b = q[(k + 1) % 4];
      ++edge_use[{std::min(a, b), std::max(a, b)}];
      ++valence[a];
    }
  std::unordered_map<long, bool> boundary;
  for (const auto& [e, n] : edge_use)
    if (n == 1) boundary[e.first] = boundary[e.second] = true;
  std::size_t irregular = 0;
  for (const auto& [v, n] : valence)
    if (!boundary.count(v) && n != 4) ++irregular;
  std::printf("%zu,%.4f,%.4f,%zu,%zu\n", sel.size(), mn, mean, m.triangles, irregular);
  return 0;
}
