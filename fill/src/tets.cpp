/// @file tets.cpp
/// Netgen's nglib behind fill::tetrahedralize. Netgen writes progress to stdout and keeps global state: calls
/// are serialised and its output is discarded.
#include "hexloom/fill/tets.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <algorithm>

#include "hexloom/core/error.hpp"

namespace nglib {
#include <netgen/nglib.h>
}

namespace hexloom::fill {
namespace {

/// Discards what Netgen prints on stdout while alive.
/// Netgen writes its progress to stdout and some diagnostics to stderr (its 3-D optimiser's "BFGS update error2",
/// harmless): while it runs, stdout goes to /dev/null and stderr to a temporary file, whose text `captured()` returns
/// (for the error message when Netgen fails; dropped otherwise). HEXLOOM_NETGEN_VERBOSE keeps both.
class QuietNetgen {
 public:
  QuietNetgen() {
    if (std::getenv("HEXLOOM_NETGEN_VERBOSE")) return;
    std::fflush(stdout);
    std::fflush(stderr);
    saved_out_ = ::dup(1);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_out_ >= 0 && null >= 0) ::dup2(null, 1);
    if (null >= 0) ::close(null);
    err_ = std::tmpfile();
    saved_err_ = err_ ? ::dup(2) : -1;
    if (saved_err_ >= 0) ::dup2(::fileno(err_), 2);
  }
  ~QuietNetgen() { restore(); }
  QuietNetgen(const QuietNetgen&) = delete;
  QuietNetgen& operator=(const QuietNetgen&) = delete;

  /// Puts stdout and stderr back; the text Netgen wrote to stderr (trimmed, at most 300 characters).
  std::string captured() {
    restore();
    return text_;
  }

 private:
  void restore() {
    std::fflush(stdout);
    std::fflush(stderr);
    if (saved_out_ >= 0) {
      ::dup2(saved_out_, 1);
      ::close(saved_out_);
      saved_out_ = -1;
    }
    if (saved_err_ >= 0) {
      ::dup2(saved_err_, 2);
      ::close(saved_err_);
      saved_err_ = -1;
    }
    if (err_) {
      std::rewind(err_);
      char buf[512];
      std::size_t n = 0;
      while ((n = std::fread(buf, 1, sizeof buf, err_)) > 0 && text_.size() < 4096) text_.append(buf, n);
      std::fclose(err_);
      err_ = nullptr;
      for (char& c : text_)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
      const auto b = text_.find_first_not_of(' '), e = text_.find_last_not_of(' ');
      text_ = b == std::string::npos ? std::string() : text_.substr(b, e - b + 1);
      if (text_.size() > 300) text_ = text_.substr(0, 300) + "...";
    }
  }
  int saved_out_ = -1, saved_err_ = -1;
  std::FILE* err_ = nullptr;
  std::string text_;
};

std::mutex& netgen_mutex() {
  static std::mutex m;
  return m;
}

double mean_edge_length(const TriSurface& s) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      sum += norm(s.points[t[(k + 1) % 3]] - s.points[t[k]]);
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 1.0;
}

double signed_volume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(cross(b - a, c - a), d - a);
}

/// Where segment (p, q) passes through triangle (a, b, c) or its edges, if it does (not counting touching at an end
/// of the segment).
std::optional<Vec3> segment_through_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  const double scale = norm(e1) * norm(e2) * norm(d);
  if (std::abs(det) <= 1e-12 * scale) return std::nullopt;  // parallel (coplanar overlaps are not looked for)
  const Vec3 s = p - a;
  const double u = dot(s, h) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 k = cross(s, e1);
  const double v = dot(d, k) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = dot(e2, k) / det;
  if (t <= 0 || t >= 1) return std::nullopt;
  return p + t * d;
}

}  // namespace

std::vector<TriangleCrossing> find_crossings(const TriSurface& s, std::size_t limit) {
  std::vector<TriangleCrossing> out;
  if (s.triangles.empty()) return out;
  BBox all;
  double edge = 0;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      all.add(s.points[t[k]]);
      edge = std::max(edge, norm(s.points[t[(k + 1) % 3]] - s.points[t[k]]));
    }
  const double cell = std::max(edge, 1e-12);
  auto index = [&](double x, double lo) { return static_cast<long>(std::floor((x - lo) / cell)); };
  std::map<std::array<long, 3>, std::vector<std::uint32_t>> grid;
  for (std::uint32_t i = 0; i < s.triangles.size(); ++i) {
    BBox b;
    for (auto n : s.triangles[i]) b.add(s.points[n]);
    for (long x = index(b.lo.x, all.lo.x); x <= index(b.hi.x, all.lo.x); ++x)
      for (long y = index(b.lo.y, all.lo.y); y <= index(b.hi.y, all.lo.y); ++y)
        for (long z = index(b.lo.z, all.lo.z); z <= index(b.hi.z, all.lo.z); ++z) grid[{x, y, z}].push_back(i);
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& [key, tris] : grid) {
    (void)key;
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (std::size_t j = i + 1; j < tris.size(); ++j) {
        const auto &A = s.triangles[tris[i]], &B = s.triangles[tris[j]];
        bool share = false;
        for (auto a : A)
          for (auto b : B) share = share || a == b;
        if (share) continue;
        const auto pair = std::minmax(tris[i], tris[j]);
        if (!seen.insert(pair).second) continue;
        std::optional<Vec3> at;
        for (int k = 0; k < 3 && !at; ++k)
          at = segment_through_triangle(s.points[A[k]], s.points[A[(k + 1) % 3]], s.points[B[0]], s.points[B[1]], s.points[B[2]]);
        for (int k = 0; k < 3 && !at; ++k)
          at = segment_through_triangle(s.points[B[k]], s.points[B[(k + 1) % 3]], s.points[A[0]], s.points[A[1]], s.points[A[2]]);
        if (at) {
          out.push_back({pair.first, pair.second, *at});
          if (out.size() >= limit) return out;
        }
      }
  }
  return out;
}

std::string check_tri_surface(const TriSurface& s) {
  if (s.triangles.empty()) return "the surface has no triangles";
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    const auto& t = s.triangles[i];
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= s.points.size()) return "triangle " + std::to_string(i) + " uses a point that does not exist";
      if (t[k] == t[(k + 1) % 3]) return "triangle " + std::to_string(i) + " repeats a point";
    }
    for (int k = 0; k < 3; ++k) {
      const auto key = std::make_pair(t[k], t[(k + 1) % 3]);
      if (++directed[key] > 1)
        return "edge " + std::to_string(key.first) + "-" + std::to_string(key.second) +
               " is used twice in the same direction (inconsistent orientation or a non-manifold edge)";
    }
  }
  for (const auto& [e, n] : directed) {
    (void)n;
    if (!directed.count({e.second, e.first}))
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " is in one triangle only (open surface)";
  }
  return {};
}

TetMesh tetrahedralize(const TriSurface& s, const TetOptions& opts) {
  if (const std::string why = check_tri_surface(s); !why.empty())
    throw MeshError("tet mesh: the surface is not closed and oriented: " + why);
  std::lock_guard<std::mutex> lock(netgen_mutex());
  TetMesh out;
  std::string failure;
  {
    QuietNetgen quiet;
    nglib::Ng_Init();
    nglib::Ng_Mesh* m = nglib::Ng_NewMesh();
    for (const Vec3& p : s.points) {
      double x[3] = {p.x, p.y, p.z};
      nglib::Ng_AddPoint(m, x);
    }
    for (const auto& t : s.triangles) {
      int pi[3] = {static_cast<int>(t[0]) + 1, static_cast<int>(t[1]) + 1, static_cast<int>(t[2]) + 1};
      nglib::Ng_AddSurfaceElement(m, nglib::NG_TRIG, pi);
    }
    nglib::Ng_Meshing_Parameters mp;
    mp.maxh = opts.max_size > 0 ? opts.max_size : opts.size_factor * mean_edge_length(s);
    nglib::Ng_RestrictMeshSizeGlobal(m, mp.maxh);  // the parameter alone does not bound the interior size
    mp.grading = opts.grading;
    mp.optsteps_3d = opts.optimize_steps;
    nglib::Ng_Result r = nglib::NG_ERROR;
    try {
      r = nglib::Ng_GenerateVolumeMesh(m, &mp);
    } catch (const std::exception& e) {
      failure = e.what();
    } catch (...) {
      failure = "unknown error";
    }
    if (failure.empty() && r != nglib::NG_OK) failure = "Netgen result " + std::to_string(static_cast<int>(r));
    if (failure.empty()) {
      const int np = nglib::Ng_GetNP(m), ne = nglib::Ng_GetNE(m);
      out.points.resize(static_cast<std::size_t>(np));
      for (int i = 0; i < np; ++i) {
        double x[3];
        nglib::Ng_GetPoint(m, i + 1, x);
        out.points[static_cast<std::size_t>(i)] = Vec3{x[0], x[1], x[2]};
      }
      out.tets.reserve(static_cast<std::size_t>(ne));
      for (int e = 1; e <= ne; ++e) {
        int pi[10];
        if (nglib::Ng_GetVolumeElement(m, e, pi) != nglib::NG_TET) {
          failure = "the mesher made an element that is not a tetrahedron";
          break;
        }
        std::array<std::uint32_t, 4> t{static_cast<std::uint32_t>(pi[0] - 1), static_cast<std::uint32_t>(pi[1] - 1),
                                       static_cast<std::uint32_t>(pi[2] - 1), static_cast<std::uint32_t>(pi[3] - 1)};
        if (signed_volume6(out.points[t[0]], out.points[t[1]], out.points[t[2]], out.points[t[3]]) < 0)
          std::swap(t[2], t[3]);
        out.tets.push_back(t);
      }
    }
    nglib::Ng_DeleteMesh(m);
    nglib::Ng_Exit();
    if (const std::string said = quiet.captured(); !failure.empty() && !said.empty())
      failure += "; Netgen said: " + said;
  }
  if (!failure.empty()) throw MeshError("tet mesh: the mesher refused the surface (" + failure + ")");
  if (out.tets.empty()) throw MeshError("tet mesh: the mesher made no tetrahedra");
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (norm(out.points[i] - s.points[i]) > 1e-9 * (1.0 + norm(s.points[i])))
      throw MeshError("tet mesh: the mesher moved or renumbered a surface point");
  return out;
}

}  // namespace hexloom::fill
