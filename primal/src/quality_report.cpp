// CUBIT-style quality report (format from journal-syntax.md §2.11, taken from a real CUBIT log).
#include "hexloom/primal/quality_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hexloom/core/parallel.hpp"
#include "hexloom/core/phases.hpp"

namespace hexloom::primal {

namespace {
quality::HexCoords hex_coords(const HexMesh& m, const Hex& h) {
  quality::HexCoords c;
  for (int i = 0; i < 8; ++i) c[i] = m.position(h[i]);
  return c;
}
quality::QuadCoords quad_coords(const QuadMesh& m, const Quad& q) {
  quality::QuadCoords c;
  for (int i = 0; i < 4; ++i) c[i] = m.position(q[i]);
  return c;
}
template <class IdT>
std::vector<IdT> all_or(std::span<const IdT> ids, std::size_t n) {
  if (!ids.empty()) return {ids.begin(), ids.end()};
  std::vector<IdT> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = IdT(i);
  return all;
}
std::uint32_t shown(std::size_t id, const QualityTableOptions& o) {
  return static_cast<std::uint32_t>(id + (o.one_based_ids ? 1 : 0));
}
}  // namespace

std::vector<double> hex_metric_values(const HexMesh& m, quality::Metric metric, std::span<const HexId> hexes) {
  const std::vector<HexId> ids = all_or(hexes, m.num_hexes());
  std::vector<double> v(ids.size());
  parallel::for_each(ids.size(), 4096, [&](std::size_t i) { v[i] = quality::hex_metric(metric, hex_coords(m, m.hex(ids[i]))); });
  return v;
}
std::vector<double> quad_metric_values(const QuadMesh& m, quality::Metric metric, std::span<const QuadId> quads) {
  std::vector<double> v;
  for (QuadId q : all_or(quads, m.num_quads())) v.push_back(quality::quad_metric(metric, quad_coords(m, m.quad(q))));
  return v;
}

namespace {
/// Summary over elements `ids`: `coords(id)` gives the corner coordinates, `value(c)` the metric and
/// `jacobian(c)` the signed Jacobian whose sign counts negative elements; extreme indices become element ids.
template <class IdT, class Coords, class Value, class Jacobian>
quality::Summary summarize_elements(quality::Metric metric, const std::vector<IdT>& ids, Coords coords, Value value,
                                    Jacobian jacobian) {
  std::vector<double> v;
  v.reserve(ids.size());
  std::size_t neg = 0;
  for (IdT id : ids) {
    auto c = coords(id);
    v.push_back(value(c));
    if (jacobian(c) <= 0) ++neg;
  }
  auto s = quality::summarize(metric, v, neg);
  if (!ids.empty()) {
    s.min_index = ids[s.min_index].idx();
    s.max_index = ids[s.max_index].idx();
  }
  return s;
}
}  // namespace

quality::Summary hex_quality(const HexMesh& m, quality::Metric metric, std::span<const HexId> hexes) {
  return summarize_elements(
      metric, all_or(hexes, m.num_hexes()), [&](HexId h) { return hex_coords(m, m.hex(h)); },
      [&](const quality::HexCoords& c) { return quality::hex_metric(metric, c); },
      [](const quality::HexCoords& c) { return quality::hex_jacobian(c); });
}

quality::Summary quad_quality(const QuadMesh& m, quality::Metric metric, std::span<const QuadId> quads) {
  return summarize_elements(
      metric, all_or(quads, m.num_quads()), [&](QuadId q) { return quad_coords(m, m.quad(q)); },
      [&](const quality::QuadCoords& c) { return quality::quad_metric(metric, c); },
      [](const quality::QuadCoords& c) { return quality::quad_jacobian(c); });
}

std::string format_quality_table(const std::vector<quality::Summary>& rows, const QualityTableOptions& opt) {
  const std::size_t n = rows.empty() ? 0 : rows.front().count;
  const std::string rule = "------------------------------------\n";
  std::string out = fmt::format(" {}{} quality, {} elements:\n", opt.prefix, opt.element, n);
  out += rule;
  out += "   Function Name    Average      Std Dev      Minimum   (id)      Maximum   (id) \n";
  out += " ---------------    ---------    ---------    ----------------    ---------------\n";
  std::size_t neg = 0;
  for (const auto& s : rows) {
    std::string mn = fmt::format("{:.3e} ({})", s.min, shown(s.min_index, opt));
    std::string mx = fmt::format("{:.3e} ({})", s.max, shown(s.max_index, opt));
    out += fmt::format(" {:>15}    {:.3e}    {:.3e}    {:<16}    {}\n", quality::to_string(s.metric), s.average,
                       s.stddev, mn, mx);
    neg = std::max(neg, s.negative_jacobian);
  }
  out += rule;
  out += fmt::format(" Negative Jacobian elements: {}\n", neg);
  if (neg > 0) out += "ERROR: Malformed element.\n";
  return out;
}

std::string format_quality_ranges(const quality::Summary& s, const std::vector<double>& values,
                                  const QualityTableOptions& opt) {
  static const char* kColours[7] = {"Red", "Magenta", "DkYellow", "Yellow", "Green", "Cyan", "Blue"};
  bool higher_better = true;
  for (auto& i : quality::all_metrics())
    if (i.metric == s.metric) higher_better = i.higher_is_better;
  std::string out = fmt::format(" {}{} quality, {} elements:\n", opt.prefix, opt.element, values.size());
  out += fmt::format("\t{} ranges from {:.3e} to {:.3e} ({} entities)\n", quality::to_string(s.metric), s.min, s.max,
                     values.size());
  const double w = (s.max - s.min) / 7.0;
  for (int b = 0; b < 7; ++b) {
    double lo = s.min + w * b, hi = b == 6 ? s.max : s.min + w * (b + 1);
    std::size_t cnt = 0;
    for (double v : values) {
      int k = w > 0 ? std::clamp(static_cast<int>((v - s.min) / w), 0, 6) : 6;
      if (k == b) ++cnt;
    }
    const char* colour = kColours[higher_better ? b : 6 - b];
    out += fmt::format("\t{:>8} ranges from {:.3e} to {:.3e} ({} entities)\n", colour, lo, hi, cnt);
  }
  return out;
}

std::string format_quality_list(quality::Metric metric, const std::vector<std::uint32_t>& ids,
                                const std::vector<double>& values, const QualityFilter& filter,
                                const QualityTableOptions& opt) {
  std::string out = fmt::format(" {} {}:\n    Id    {}\n", opt.element, "elements", quality::to_string(metric));
  std::size_t n = std::min(ids.size(), values.size());
  for (std::size_t i = 0; i < n; ++i)
    if (filter.keeps(values[i])) out += fmt::format(" {:>6}    {:.3e}\n", shown(ids[i], opt), values[i]);
  return out;
}

MeshSummary mesh_summary(const HexMesh& m, double seconds) {
  phases::Scope phase("quality summary");
  MeshSummary s;
  s.hexes = m.num_hexes();
  s.nodes = m.num_nodes();
  s.seconds = seconds;
  auto sj = hex_metric_values(m, quality::Metric::ScaledJacobian);
  if (!sj.empty()) {
    s.min_sj = *std::min_element(sj.begin(), sj.end());
    double sum = 0;
    for (double v : sj) {
      sum += v;
      if (v <= 0) ++s.negative;
    }
    s.avg_sj = sum / sj.size();
  }
  return s;
}

std::string format_mesh_summary(const MeshSummary& s, std::string_view what) {
  std::string neg = s.negative > 0 ? fmt::format(", {} negative", s.negative) : "";
  return fmt::format("{} meshed: {} hexes, {} nodes, scaled Jacobian min {:.3f} avg {:.3f}{}, {:.2f} s", what, s.hexes,
                     s.nodes, s.min_sj, s.avg_sj, neg, s.seconds);
}

}  // namespace hexloom::primal
