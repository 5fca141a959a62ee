// Element quality metrics after Verdict (Stimpson, Simpson, Knupp, Ernst, SAND2007-1751) and
// Knupp, "Achieving finite element mesh quality via optimization of the Jacobian matrix norm" (2000).
#include "hexloom/quality/metrics.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace hexloom::quality {

namespace {
constexpr double kBig = 1e30;
// Corner c, its x/y/z neighbours, and the sign of the reference (unit cube) determinant.
constexpr int kNb[8][3] = {{1, 3, 4}, {0, 2, 5}, {3, 1, 6}, {2, 0, 7}, {5, 7, 0}, {4, 6, 1}, {7, 5, 2}, {6, 4, 3}};
constexpr int kSign[8] = {1, -1, 1, -1, -1, 1, -1, 1};

double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

struct Frame { Vec3 a, b, c; };
// Columns of the corner Jacobian in right-handed order.
Frame corner_frame(const HexCoords& p, int c) {
  Vec3 a = p[kNb[c][0]] - p[c], b = p[kNb[c][1]] - p[c], d = p[kNb[c][2]] - p[c];
  if (kSign[c] < 0) return {b, a, d};
  return {a, b, d};
}
Frame center_frame(const HexCoords& p) {
  Vec3 x = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  Vec3 y = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  Vec3 z = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  return {x * 0.25, y * 0.25, z * 0.25};
}
double frob2(const Frame& f) { return dot(f.a, f.a) + dot(f.b, f.b) + dot(f.c, f.c); }
double condition_of(const Frame& f) {
  double d = det3(f.a, f.b, f.c);
  if (d <= 0) return kBig;
  // |A^-1|_F = |adj A|_F / det; adj columns are cross products
  Vec3 r0 = cross(f.b, f.c), r1 = cross(f.c, f.a), r2 = cross(f.a, f.b);
  double adj = std::sqrt(dot(r0, r0) + dot(r1, r1) + dot(r2, r2));
  return std::sqrt(frob2(f)) * adj / d / 3.0;
}
double scaled(const Frame& f) {
  double la = norm(f.a), lb = norm(f.b), lc = norm(f.c);
  if (la == 0 || lb == 0 || lc == 0) return 0;
  return det3(f.a, f.b, f.c) / (la * lb * lc);
}
std::string lower(std::string_view s) {
  std::string out;
  for (char ch : s)
    if (!std::isspace(static_cast<unsigned char>(ch)) && ch != '_') out += static_cast<char>(std::tolower(ch));
  return out;
}
}  // namespace

const std::vector<MetricInfo>& all_metrics() {
  static const std::vector<MetricInfo> m = {
      {Metric::ScaledJacobian, "Scaled Jacobian", true}, {Metric::Jacobian, "Jacobian", true},
      {Metric::Shape, "Shape", true},                    {Metric::ConditionNumber, "Condition No.", false},
      {Metric::Skew, "Skew", false},                     {Metric::AspectRatio, "Aspect Ratio", false}};
  return m;
}
std::string_view to_string(Metric m) {
  for (auto& i : all_metrics())
    if (i.metric == m) return i.name;
  return "?";
}
std::optional<Metric> parse_metric(std::string_view words) {
  std::string w = lower(words);
  if (w == "scaledjacobian") return Metric::ScaledJacobian;
  if (w == "jacobian") return Metric::Jacobian;
  if (w == "shape") return Metric::Shape;
  if (w == "conditionnumber" || w == "condition" || w == "conditionno.") return Metric::ConditionNumber;
  if (w == "skew") return Metric::Skew;
  if (w == "aspectratio") return Metric::AspectRatio;
  return std::nullopt;
}

double hex_scaled_jacobian(const HexCoords& p) {
  double m = scaled(center_frame(p));
  for (int c = 0; c < 8; ++c) m = std::min(m, scaled(corner_frame(p, c)));
  return m;
}
double hex_jacobian(const HexCoords& p) {
  Frame f = center_frame(p);
  double m = det3(f.a, f.b, f.c);
  for (int c = 0; c < 8; ++c) {
    Frame g = corner_frame(p, c);
    m = std::min(m, det3(g.a, g.b, g.c));
  }
  return m;
}
double hex_shape(const HexCoords& p) {
  double m = 1.0;
  for (int c = 0; c < 8; ++c) {
    Frame f = corner_frame(p, c);
    double d = det3(f.a, f.b, f.c);
    if (d <= 0) return 0;
    m = std::min(m, 3.0 * std::pow(d, 2.0 / 3.0) / frob2(f));
  }
  return m;
}
double hex_condition(const HexCoords& p) {
  double m = condition_of(center_frame(p));
  for (int c = 0; c < 8; ++c) m = std::max(m, condition_of(corner_frame(p, c)));
  return m;
}
double hex_skew(const HexCoords& p) {
  Frame f = center_frame(p);
  Vec3 a = normalized(f.a), b = normalized(f.b), c = normalized(f.c);
  return std::max({std::abs(dot(a, b)), std::abs(dot(a, c)), std::abs(dot(b, c))});
}
double hex_aspect_ratio(const HexCoords& p) {
  Frame f = center_frame(p);
  double l[3] = {norm(f.a), norm(f.b), norm(f.c)};
  double lo = std::min({l[0], l[1], l[2]}), hi = std::max({l[0], l[1], l[2]});
  return lo > 0 ? hi / lo : kBig;
}
double hex_metric(Metric m, const HexCoords& p) {
  switch (m) {
    case Metric::ScaledJacobian: return hex_scaled_jacobian(p);
    case Metric::Jacobian: return hex_jacobian(p);
    case Metric::Shape: return hex_shape(p);
    case Metric::ConditionNumber: return hex_condition(p);
    case Metric::Skew: return hex_skew(p);
    case Metric::AspectRatio: return hex_aspect_ratio(p);
  }
  return 0;
}

namespace {
Vec3 quad_normal(const QuadCoords& p) { return normalized(cross(p[2] - p[0], p[3] - p[1])); }
}  // namespace
double quad_scaled_jacobian(const QuadCoords& p) {
  Vec3 n = quad_normal(p);
  double m = 1.0;
  for (int c = 0; c < 4; ++c) {
    Vec3 a = p[(c + 1) % 4] - p[c], b = p[(c + 3) % 4] - p[c];
    double la = norm(a), lb = norm(b);
    if (la == 0 || lb == 0) return 0;
    m = std::min(m, dot(cross(a, b), n) / (la * lb));
  }
  return m;
}
double quad_jacobian(const QuadCoords& p) {
  Vec3 n = quad_normal(p);
  double m = kBig;
  for (int c = 0; c < 4; ++c) m = std::min(m, dot(cross(p[(c + 1) % 4] - p[c], p[(c + 3) % 4] - p[c]), n));
  return m;
}
double quad_shape(const QuadCoords& p) {
  Vec3 n = quad_normal(p);
  double m = 1.0;
  for (int c = 0; c < 4; ++c) {
    Vec3 a = p[(c + 1) % 4] - p[c], b = p[(c + 3) % 4] - p[c];
    double d = dot(cross(a, b), n);
    if (d <= 0) return 0;
    m = std::min(m, 2.0 * d / (dot(a, a) + dot(b, b)));
  }
  return m;
}
double quad_condition(const QuadCoords& p) {
  Vec3 n = quad_normal(p);
  double m = 1.0;
  for (int c = 0; c < 4; ++c) {
    Vec3 a = p[(c + 1) % 4] - p[c], b = p[(c + 3) % 4] - p[c];
    double d = dot(cross(a, b), n);
    if (d <= 0) return kBig;
    m = std::max(m, (dot(a, a) + dot(b, b)) / (2.0 * d));
  }
  return m;
}
double quad_skew(const QuadCoords& p) {
  Vec3 x = normalized((p[1] - p[0]) + (p[2] - p[3])), y = normalized((p[3] - p[0]) + (p[2] - p[1]));
  return std::abs(dot(x, y));
}
double quad_aspect_ratio(const QuadCoords& p) {
  double lx = norm((p[1] - p[0]) + (p[2] - p[3])), ly = norm((p[3] - p[0]) + (p[2] - p[1]));
  double lo = std::min(lx, ly), hi = std::max(lx, ly);
  return lo > 0 ? hi / lo : kBig;
}
double quad_metric(Metric m, const QuadCoords& p) {
  switch (m) {
    case Metric::ScaledJacobian: return quad_scaled_jacobian(p);
    case Metric::Jacobian: return quad_jacobian(p);
    case Metric::Shape: return quad_shape(p);
    case Metric::ConditionNumber: return quad_condition(p);
    case Metric::Skew: return quad_skew(p);
    case Metric::AspectRatio: return quad_aspect_ratio(p);
  }
  return 0;
}

Summary summarize(Metric m, const std::vector<double>& v, std::size_t negative_jacobian) {
  Summary s;
  s.metric = m;
  s.count = v.size();
  s.negative_jacobian = negative_jacobian;
  if (v.empty()) return s;
  double sum = 0, sum2 = 0;
  s.min = std::numeric_limits<double>::max();
  s.max = -std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    sum2 += v[i] * v[i];
    if (v[i] < s.min) { s.min = v[i]; s.min_index = i; }
    if (v[i] > s.max) { s.max = v[i]; s.max_index = i; }
  }
  s.average = sum / v.size();
  s.stddev = std::sqrt(std::max(0.0, sum2 / v.size() - s.average * s.average));
  return s;
}

}  // namespace hexloom::quality
