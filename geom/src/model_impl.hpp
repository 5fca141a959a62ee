#pragma once
// Internal: the OCCT side of geom::Model. Only geom/src includes this header.
//
// Invariant: the solids of different volumes never share a TShape ("independent topology"). Merging is done
// at the id level: a merged surface id has one alias (a TopoDS_Face) in each volume it bounds, all of them
// geometrically coincident. The first alias (lowest volume id) is the representative used for evaluation.
#include <BRepAdaptor_Curve.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopTools_DataMapOfShapeListOfShape.hxx>
#include <TopTools_DataMapOfShapeShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <array>
#include <functional>
#include <map>
#include <set>
#include <memory>
#include <string>
#include <vector>

#include "hexloom/geom/model.hpp"

namespace hexloom::geom {

inline Vec3 to_vec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
inline Vec3 to_vec(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }
inline gp_Pnt to_pnt(const Vec3& v) { return {v.x, v.y, v.z}; }

[[noreturn]] void no_such(EntityType t, int id);

/// One shape of an id in one volume.
struct Alias {
  int volume = 0;
  TopoDS_Shape shape;
};

/// One id space of sub-entities (surfaces, curves, vertices): id -> aliases, shape -> id (IsSame).
/// Positive ids are visible; negative ids are hidden (seams and seam-only vertices).
struct IdSpace {
  std::map<int, std::vector<Alias>> aliases;
  TopTools_DataMapOfShapeInteger index;
  int next = 1, next_hidden = -1, last = 0;

  int find(const TopoDS_Shape& s) const {
    const int* p = index.Seek(s);
    return p ? *p : 0;
  }
  bool has(int id) const { return aliases.count(id) != 0; }
  int fresh(bool hidden) {
    if (hidden) return next_hidden--;
    last = next;
    return next++;
  }
  void bind(int id, int volume, const TopoDS_Shape& s) {
    auto& v = aliases[id];
    Alias a{volume, s};
    auto it = v.begin();
    while (it != v.end() && it->volume < volume) ++it;
    v.insert(it, a);
    index.Bind(s, id);
  }
  bool used_in(int id, int volume) const {
    auto it = aliases.find(id);
    if (it == aliases.end()) return false;
    for (const Alias& a : it->second)
      if (a.volume == volume) return true;
    return false;
  }
  const TopoDS_Shape* in_volume(int id, int volume) const {
    auto it = aliases.find(id);
    if (it == aliases.end()) return nullptr;
    for (const Alias& a : it->second)
      if (a.volume == volume) return &a.shape;
    return nullptr;
  }
  void unbind_volume(int volume) {
    for (auto it = aliases.begin(); it != aliases.end();) {
      auto& v = it->second;
      for (auto a = v.begin(); a != v.end();) {
        if (a->volume == volume) {
          index.UnBind(a->shape);
          a = v.erase(a);
        } else {
          ++a;
        }
      }
      it = v.empty() ? aliases.erase(it) : std::next(it);
    }
  }
  void clear() { *this = IdSpace{}; }
};

/// A volume to add in Impl::commit.
struct NewVolume {
  int id = 0;    ///< volume id (an existing one being replaced, or from Impl::fresh_volume())
  int body = 0;  ///< body id (existing or from Impl::fresh_body())
  TopoDS_Shape solid;
  std::vector<TopoDS_Face> face_order;  ///< optional id order of the faces (primitives)
};

/// History of an operation: images (in the new solids) of a sub-shape of an old volume.
using ImageFn = std::function<void(int old_volume, const TopoDS_Shape& old, TopTools_ListOfShape& images)>;

/// Virtual topology (composite.cpp, hexloom/geom/composite.hpp): composite curves and surfaces are views over
/// ordinary entities. A composite has an id of its kind (taken from the id space, so no real entity gets it later)
/// but no shape; its members stay in the id spaces (addressable) and are hidden from the topology queries.
struct CompositeCurve {
  std::vector<CurveUse> chain;      ///< members in the composite's direction (forward: member runs start -> end)
  std::vector<double> start, len;   ///< arc length where each member starts, member lengths
  double length = 0;
  std::array<int, 2> ends{0, 0};    ///< start and end vertex (equal for a closed chain)
  std::vector<int> hidden;          ///< vertices inside the chain
};
struct CompositeSurface {
  std::vector<int> members;
  std::vector<int> hidden_curves, hidden_vertices;
  std::vector<std::vector<CurveUse>> loops;  ///< boundary of the union in member curves, outer loop first
  Vec3 normal;                               ///< area-weighted mean normal (first volume's orientation)
  bool planar = false;                       ///< all members in one plane
};
struct Composites {
  std::map<int, CompositeCurve> curves;
  std::map<int, CompositeSurface> surfaces;
  std::map<int, int> curve_of;            ///< member curve -> composite curve
  std::map<int, int> surface_of;          ///< member surface -> composite surface
  std::map<int, int> inner_curve_of;      ///< curve inside a composite surface -> composite surface
  std::map<int, int> vertex_of_curve;     ///< vertex hidden by a composite curve -> that composite
  std::map<int, int> vertex_of_surface;   ///< vertex hidden inside a composite surface -> that composite
  [[nodiscard]] bool empty() const { return curves.empty() && surfaces.empty(); }
  void reindex();
};

struct Model::Impl {
  struct Vol {
    TopoDS_Shape solid;
    int body = 0;
  };
  std::map<int, Vol> vols;
  /// Free vertices and free curves (bottom-up creation, construct.cpp): owner key (negative, never a volume id)
  /// -> a TopoDS_Vertex or TopoDS_Edge. Their ids' aliases carry the owner key in Alias::volume. Sheet bodies
  /// (surfaces without a solid) are volumes of `vols` whose shape is a FACE or SHELL.
  std::map<int, TopoDS_Shape> free;
  int next_free = -1;
  std::map<int, std::vector<int>> bodies;  ///< body id -> volume ids
  int next_volume = 1, last_volume = 0, next_body = 1, last_body = 0;
  IdSpace surfaces, curves, vertices;
  std::map<int, std::string> names[5];  ///< per EntityType
  std::set<int> no_merge[5];            ///< `<type> <ids> merge off`
  double merge_tol = 5e-4;
  std::string unit;

  /// Evaluation caches (per id; cleared by every change of the model). Model is not thread-safe.
  struct Caches {
    std::map<int, std::unique_ptr<BRepTopAdaptor_FClass2d>> uv_classifier;
    std::map<int, Handle(ShapeAnalysis_Surface)> uv_inverse;
    std::map<int, std::unique_ptr<BRepClass3d_SolidClassifier>> solid_classifier;
    std::map<int, double> face_area;  ///< Model::surface_area of faces (B-spline faces take 0.3-0.8 s each)
    std::map<int, BBox> face_box;     ///< exact boxes of faces (members of composites, projections)
    std::map<int, double> solid_volume;  ///< Model::volume_measure (curvature sizing asks for it per curve)
  };
  mutable Caches cache;
  void invalidate() const { cache = Caches{}; }
  /// After a change of virtual topology only (composites): the faces and solids are the same, so their areas and
  /// volumes are kept.
  void invalidate_composites() const {
    std::map<int, double> areas = std::move(cache.face_area);
    std::map<int, BBox> boxes = std::move(cache.face_box);
    std::map<int, double> volumes = std::move(cache.solid_volume);
    cache = Caches{};
    cache.face_area = std::move(areas);
    cache.face_box = std::move(boxes);
    cache.solid_volume = std::move(volumes);
  }
  BRepTopAdaptor_FClass2d& uv_classifier(int s) const;
  ShapeAnalysis_Surface& uv_inverse(int s) const;
  BRepClass3d_SolidClassifier& solid_classifier(int v) const;

  int fresh_volume() { last_volume = next_volume; return next_volume++; }
  int fresh_body() { last_body = next_body; return next_body++; }
  /// R5: the body id of a lump split off a result: its volume's id when no body has it (neither a live one nor one
  /// of `pending`, the bodies of the same operation not yet committed), else the next body id.
  int split_off_body(int volume, const std::vector<NewVolume>& pending);
  /// Owner key of a new free vertex or curve (a NewVolume with this id is committed into `free`).
  int fresh_free() { return next_free--; }

  /// The shape an alias lives in: the volume's solid (or sheet) for a volume id, the free shape for a free key.
  const TopoDS_Shape& owner(int key) const;
  /// True when the volume is a sheet body's (a face or shell, no solid).
  bool is_sheet(int v) const;

  const TopoDS_Shape& solid(int v) const;
  const TopoDS_Face& face(int s) const;   ///< representative, oriented as in its first volume
  const TopoDS_Edge& edge(int c) const;   ///< representative, FORWARD
  const TopoDS_Vertex& vertex(int v) const;
  IdSpace& space(EntityType t);
  const IdSpace& space(EntityType t) const;
  void check_volumes(const std::vector<int>& vols_in, const char* cmd) const;

  /// Replace/remove/add volumes in one step (negative ids: free vertices and curves, see `free`) and reassign
  /// sub-entity ids as CUBIT does (docs/ids.md): the new volumes are registered in the order of `added` (the
  /// result order); a new sub-shape keeps the id of the old sub-shape it is the only image of, when that one was
  /// neither split nor trimmed (same area / length; any image when `keep_modified`: transforms), the first image
  /// of an old vertex keeps its id; an id already used in the same volume, or held by another volume with a
  /// non-coincident shape, is not taken. Every other sub-shape gets a fresh id, in the order of ids.hpp. Ids
  /// left without alias vanish. `preset` lists extra candidates (a new sub-shape and an existing id it may take),
  /// for new shapes that continue entities of volumes that stay (a free vertex shared by two free curves).
  void commit(const std::vector<int>& removed, std::vector<NewVolume> added, const ImageFn& images = {},
              const std::vector<std::pair<TopoDS_Shape, int>>& preset = {}, bool keep_modified = false);
  /// Register a new body+volume from a solid (primitives, import). @return the volume id.
  int add_solid(const TopoDS_Shape& solid, const std::vector<TopoDS_Face>& face_order = {}, int body = 0);
  /// Sub-shapes of a shape of the given type, as ids (sorted, visible only unless `hidden`).
  std::vector<int> sub_ids(const TopoDS_Shape& s, int type, bool hidden = false) const;
  /// Id-level merge of coincident entities between the given volumes (only pairs `allowed` accepts, if given,
  /// never entities in no_merge). @return surface merges made.
  int merge_ids(const std::vector<int>& volumes, const std::function<bool(EntityType, int, int)>& allowed = {});
  /// Volumes sharing any id with v.
  std::vector<int> merge_partners(int v) const;
  /// True when an alias edge of curve c runs in the same direction as the curve's representative.
  bool same_direction_as_rep(int c, const TopoDS_Edge& alias) const;
  /// Forget names of ids that no longer exist.
  void prune_names();
  /// Virtual topology (composite.cpp).
  Composites composites;
  const CompositeCurve* ccurve(int c) const;
  const CompositeSurface* csurface(int s) const;
  /// A list of ids as the topology queries show it: members replaced by their composite, hidden ids dropped.
  std::vector<int> view(EntityType t, const std::vector<int>& ids) const;
  /// Loops with the uses of each composite curve's members replaced by one use of the composite.
  std::vector<std::vector<CurveUse>> collapse_loops(std::vector<std::vector<CurveUse>> loops) const;
  /// Drop composites whose members changed (after commit).
  void prune_composites();
};

// ---- helpers shared by the geom sources ----
/// Sew faces into a closed, outward-oriented solid (null shape if impossible). primitives.cpp.
TopoDS_Shape solid_from_faces(const std::vector<TopoDS_Shape>& faces, double tol);
/// Geometric coincidence of two vertices / edges / faces within tol.
bool coincident(const TopoDS_Shape& a, const TopoDS_Shape& b, double tol);
/// Deep copies of solids, so that no TShape is shared between them (the invariant), with the map from
/// each input sub-shape to its copies (several when the input solids shared it).
class CopySet {
 public:
  /// Copy a solid derived from the given old volumes (empty: from any); @return the copy.
  const TopoDS_Shape& add(const TopoDS_Shape& solid, std::vector<int> origins = {});
  /// Copies of s, restricted to the copies derived from old volume `origin` (0: all copies).
  void images(const TopoDS_Shape& s, TopTools_ListOfShape& out, int origin = 0) const;
  [[nodiscard]] const std::vector<TopoDS_Shape>& solids() const { return copies_; }

 private:
  std::vector<TopoDS_Shape> copies_;
  std::vector<std::vector<int>> origins_;
  std::vector<TopTools_DataMapOfShapeShape> maps_;
};
/// Solids of a shape (COMPOUND results included, P5).
std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& s);
/// Up to n UV points strictly inside a face (UV grid, then triangle centroids for slivers); empty if none.
std::vector<std::array<double, 2>> face_interior_uvs(const TopoDS_Face& f, int n);
/// Area of a face: exact integration on untrimmed rectangular UV domains, BRepGProp otherwise.
double face_area_accurate(const TopoDS_Face& f);
/// Measures.
/// Arc length of a curve between two parameters, to 1e-10 of the length (GCPnts' default Gauss rule is 0.13 % long
/// on a full 2:1 ellipse); `arc_point` the parameter at arc length s from t0 with the same accuracy. evaluation.cpp.
double arc_length(const BRepAdaptor_Curve& ac, double t0, double t1);
double arc_parameter(const BRepAdaptor_Curve& ac, double s, double t0);
double shape_volume(const TopoDS_Shape& s);
Vec3 shape_centroid(const TopoDS_Shape& s);
BBox shape_bbox(const TopoDS_Shape& s, bool exact = true);

/// The projection of p onto the closest member of composite surface cs ((u, v) on that member, returned in `member`
/// if given): members by the distance to their boxes, each one's untrimmed foot first and the trimmed search only for
/// a member whose foot is outside its trim and nearer than the best so far (evaluation.cpp).
Projection closest_member(const Model& model, const CompositeSurface& cs, const Vec3& p, int* member);

}  // namespace hexloom::geom
