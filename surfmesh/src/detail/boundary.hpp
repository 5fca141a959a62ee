#pragma once
/// @file boundary.hpp
/// Internal: the meshed boundary loops of a surface in its 2-D domain, and corner picking.
#include <vector>

#include "detail/surface_domain.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/specs.hpp"

namespace hexloom::surfmesh::detail {

/// One loop of boundary nodes, material on the left (outer loop counter-clockwise, holes clockwise).
struct BoundaryLoop {
  std::vector<NodeId> nodes;  ///< each node once (closing node not repeated)
  std::vector<Vec2> uv;       ///< 2-D domain coordinates, unwrapped along the loop
  std::vector<int> use;       ///< index (in the geom loop) of the curve use starting at node i
  std::vector<int> vertex;    ///< geom vertex at node i, 0 if the node is inside a curve
  std::vector<geom::CurveUse> curves;  ///< the geom loop, in this loop's direction
  std::vector<std::size_t> use_start;  ///< node index where each curve use starts
  double signed_area = 0;
};

/// One curve use of a loop as it runs in the 2-D domain.
struct DomainUse {
  int curve = 0;
  bool forward = true;  ///< direction along the loop (may differ from geom's flag on closed curves)
  bool side = true;     ///< pcurve side passed to Model::curve_uv_on_surface (seams)
  Vec2 shift;           ///< whole periods added to the pcurve
};
/// A geometric loop in the 2-D domain, material on the left (outer counter-clockwise, holes clockwise).
struct DomainLoop {
  std::vector<DomainUse> uses;
  std::vector<double> angle;  ///< interior angle (radians, in the 2-D domain) at the start of each use
  double signed_area = 0;
};

/// The loops of a surface, with directions, seam sides and period shifts found so that each loop
/// closes in the 2-D domain (geom's flags on closed curves and seams are only a first guess).
/// @throw MeshError if a loop cannot be closed.
std::vector<DomainLoop> domain_loops(const geom::Model& model, const SurfaceDomain& dom, int surface);

/// 2-D point of a curve at parameter t for a use.
Vec2 use_point(const geom::Model& model, const SurfaceDomain& dom, int surface, const DomainUse& u, double t);

/// Loops of a surface whose curves are all meshed. Outer loop first.
/// @throw MeshError if a curve of the surface is not meshed.
std::vector<BoundaryLoop> boundary_loops(const geom::Model& model, const ModelMesh& mesh, const SurfaceDomain& dom,
                                         int surface, const std::vector<DomainLoop>& loops);

/// CUBIT vertex type from an interior angle (radians): end < 135 deg <= side < 225 <= corner < 315 <= reversal.
VertexType vertex_type_from_angle(double angle);

/// Vertex types at the start of each use of a loop, from its 2-D angles (overrides from `spec` win).
std::vector<VertexType> loop_vertex_types(const geom::Model& model, const DomainLoop& loop, const SurfaceSpec* spec);

/// Turn of a vertex type, in quarter turns: end +1, side 0, corner -1, reversal -2.
int vertex_turn(VertexType t);

/// Logical sides of a loop for submapping: for each curve use, its direction 0..3 (+i, +j, -i, -j).
/// @return empty if the turns do not add up to 4 (not rectilinear) or no vertex is an end.
std::vector<int> loop_directions(const std::vector<VertexType>& types);

}  // namespace hexloom::surfmesh::detail
