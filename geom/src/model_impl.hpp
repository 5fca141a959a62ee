#pragma once
// Internal: the OCCT side of geom::Model. Only geom/src includes this header.
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>

#include <map>
#include <string>
#include <vector>

#include "hexloom/geom/model.hpp"

namespace hexloom::geom {

/// One id space: id -> shape, shape -> id (IsSame semantics).
struct IdSpace {
  std::map<int, TopoDS_Shape> shapes;
  TopTools_DataMapOfShapeInteger index;
  int next = 1;
  int find(const TopoDS_Shape& s) const {
    const int* p = index.Seek(s);
    return p ? *p : 0;
  }
  int add(const TopoDS_Shape& s) {
    if (int id = find(s)) return id;
    int id = next++;
    shapes[id] = s;
    index.Bind(s, id);
    return id;
  }
  void remove(int id) {
    auto it = shapes.find(id);
    if (it == shapes.end()) return;
    index.UnBind(it->second);
    shapes.erase(it);
  }
  void clear() { shapes.clear(); index.Clear(); next = 1; }
};

struct Model::Impl {
  std::map<int, std::vector<int>> bodies;  ///< body id -> volume ids
  std::map<int, int> volume_body;
  IdSpace volumes, surfaces, curves, vertices;
  std::map<int, std::string> names[5];  ///< per EntityType

  const TopoDS_Solid& solid(int v) const;
  const TopoDS_Face& face(int s) const;   ///< oriented as in its first volume
  const TopoDS_Edge& edge(int c) const;   ///< FORWARD
  const TopoDS_Vertex& vertex(int v) const;

  /// Register a solid as a new volume in a new body (or `body` if given): assigns ids to its
  /// surfaces (in `face_order` if given, else exploration order), curves and vertices.
  int add_volume(const TopoDS_Shape& solid, const std::vector<TopoDS_Face>& face_order = {}, int body = 0);
  /// Sub-shapes of a volume of the given type, as ids (sorted).
  std::vector<int> sub_ids(const TopoDS_Shape& s, int type) const;
};

}  // namespace hexloom::geom
