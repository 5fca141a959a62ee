/// @file front.cpp
/// Journalled mutations of the whisker-weaving front (see front.hpp).
#include "front.hpp"

#include <algorithm>

#include "hexloom/core/error.hpp"

namespace hexloom::weave::detail {

void Front::begin() {
  if (frames_.empty()) log_.clear();
  frames_.push_back({log_.size(), counters});
}

void Front::commit() {
  HEXLOOM_ASSERT(!frames_.empty(), "weave front: commit without begin");
  frames_.pop_back();
  if (frames_.empty()) {
    if (track_versions) {
      commit_scratch_.clear();
      journal_nodes_from(0, commit_scratch_);
      for (U v : commit_scratch_) {
        if (v >= node_version.size()) node_version.resize(v + 1 + (v >> 2), 0);
        node_version[v] = ++version_clock;
      }
      for (const Undo& u : log_)
        if (u.op == Op::SheetUnion) ++committed_sheet_unions;
    }
    log_.clear();
  }
}

void Front::journal_nodes(std::vector<U>& out) const {
  journal_nodes_from(frames_.empty() ? 0 : frames_.back().log_size, out);
}

bool Front::journal_unites_sheets() const {
  for (std::size_t i = frames_.empty() ? 0 : frames_.back().log_size; i < log_.size(); ++i)
    if (log_[i].op == Op::SheetUnion) return true;
  return false;
}

void Front::journal_nodes_from(std::size_t from, std::vector<U>& out) const {
  for (std::size_t i = from; i < log_.size(); ++i) {
    const Undo& u = log_[i];
    switch (u.op) {
      case Op::NodeNew:
      case Op::NodeDead:
      case Op::FaceListPush:
      case Op::FaceListErase:
      case Op::HexListPush:
      case Op::HexListErase: out.push_back(u.a); break;
      case Op::FaceNode:
        out.push_back(u.c);
        [[fallthrough]];
      case Op::FaceNew:
      case Op::FaceFront:
      case Op::FaceReturn:
      case Op::FaceTwin:
      case Op::FaceHexOut:
        for (U v : faces[u.a].n) out.push_back(v);
        break;
      case Op::HexNode:
        out.push_back(u.c);
        [[fallthrough]];
      case Op::HexNew:
      case Op::HexDead:
        for (U v : hexes[u.a].n) out.push_back(v);
        break;
      default: break;
    }
  }
}

void Front::touched_nodes(std::vector<U>& out) const {
  const std::size_t from = frames_.empty() ? 0 : frames_.back().log_size;
  for (std::size_t i = from; i < log_.size(); ++i) {
    const Undo& u = log_[i];
    switch (u.op) {
      case Op::FaceNew:
      case Op::FaceFront:
      case Op::FaceNode:
      case Op::FaceReturn:
        for (U v : faces[u.a].n) out.push_back(v);
        break;
      case Op::FaceListErase:
      case Op::FaceListPush:
        out.push_back(u.a);
        break;
      default:
        break;
    }
  }
}

void Front::rollback() {
  HEXLOOM_ASSERT(!frames_.empty(), "weave front: rollback without begin");
  const Frame fr = frames_.back();
  frames_.pop_back();
  while (log_.size() > fr.log_size) {
    const Undo u = log_.back();
    log_.pop_back();
    if (u.op != Op::NodeNew && u.op != Op::FaceNew) mark_op(u.op, u.a);  // before: a face's old nodes
    switch (u.op) {
      case Op::NodeNew: nodes.pop_back(); break;
      case Op::FaceNew:
        --chords.size[chords.find(faces.back().chord)];
        faces.pop_back();
        --front_faces;
        break;
      case Op::HexNew: hexes.pop_back(); hex_dead.pop_back(); break;
      case Op::FaceListPush: nodes[u.a].faces.pop_back(); break;
      case Op::FaceListErase: {
        auto& l = nodes[u.a].faces;
        l.push_back(l[u.b]);
        l[u.b] = u.c;
        break;
      }
      case Op::HexListPush: nodes[u.a].hexes.pop_back(); break;
      case Op::FaceNode:
        faces[u.a].n[u.b] = u.c;
        mark_fan_changed(u.c);
        break;
      case Op::FaceFront:
        faces[u.a].front = u.b != 0;
        if (u.b) ++front_faces; else --front_faces;
        break;
      case Op::FaceTwin: faces[u.a].twin = u.b; break;
      case Op::FaceHexOut: faces[u.a].hex_out = u.b; break;
      case Op::HexNode: hexes[u.a].n[u.b] = u.c; break;
      case Op::NodeDead: nodes[u.a].alive = true; break;
      case Op::SheetUnion: sheets.parent[u.a] = u.a; sheets.size[u.b] -= sheets.size[u.a]; break;
      case Op::ChordUnion: chords.parent[u.a] = u.a; chords.size[u.b] -= chords.size[u.a]; break;
      case Op::FaceReturn: {
        faces[u.a].front = false;
        --front_faces;
        for (std::size_t k = 0; k < 4; ++k) nodes[faces[u.a].n[k]].faces.pop_back();
        break;
      }
      case Op::HexDead: hex_dead[u.a] = false; break;
      case Op::HexListErase: {
        auto& l = nodes[u.a].hexes;
        l.push_back(l[u.b]);
        l[u.b] = u.c;
        break;
      }
      case Op::ChordNew: chords.parent.pop_back(); chords.size.pop_back(); break;
    }
  }
  counters = fr.counters;
}

U Front::new_node(const Vec3& p) {
  nodes.emplace_back();
  nodes.back().pos = p;
  nodes.back().faces.reserve(6);
  nodes.back().hexes.reserve(8);
  push(Op::NodeNew, static_cast<U>(nodes.size() - 1));
  return static_cast<U>(nodes.size() - 1);
}

U Front::new_face(const std::array<U, 4>& n, const std::array<U, 2>& sheet, U chord, U hex_in) {
  FaceRec f;
  f.n = n;
  f.sheet = sheet;
  f.chord = chord;
  f.hex_in = hex_in;
  faces.push_back(f);
  U id = static_cast<U>(faces.size() - 1);
  ++front_faces;
  push(Op::FaceNew, id);
  ++chords.size[chords.find(chord)];  // a chord's weight is its number of faces (undone with FaceNew)
  for (U v : n) {
    nodes[v].faces.push_back(id);
    push(Op::FaceListPush, v);
  }
  return id;
}

void Front::list_erase(U v, U f) {
  auto& l = nodes[v].faces;
  for (std::size_t i = 0; i < l.size(); ++i)
    if (l[i] == f) {
      push(Op::FaceListErase, v, static_cast<U>(i), f);
      l[i] = l.back();
      l.pop_back();
      return;
    }
  HEXLOOM_ASSERT(false, "weave front: face missing from the face list of its node");
}

void Front::leave_front(U f) {
  HEXLOOM_ASSERT(faces[f].front, "weave front: face already off the front");
  push(Op::FaceFront, f, 1);
  faces[f].front = false;
  --front_faces;
  for (U v : faces[f].n) list_erase(v, f);
}

U Front::new_hex(const HexRec& h) {
  hexes.push_back(h);
  hex_dead.push_back(false);
  U id = static_cast<U>(hexes.size() - 1);
  push(Op::HexNew, id);
  for (U v : h.n) {
    nodes[v].hexes.push_back(id);
    push(Op::HexListPush, v);
  }
  return id;
}

void Front::set_face_node(U f, int k, U v) {
  push(Op::FaceNode, f, static_cast<U>(k), faces[f].n[k]);
  faces[f].n[k] = v;
  mark_fan_changed(v);
}
void Front::set_twin(U f, U g) {
  push(Op::FaceTwin, f, faces[f].twin);
  faces[f].twin = g;
}
void Front::set_hex_out(U f, U h) {
  push(Op::FaceHexOut, f, faces[f].hex_out);
  faces[f].hex_out = h;
}
void Front::set_hex_node(U h, int k, U v) {
  push(Op::HexNode, h, static_cast<U>(k), hexes[h].n[k]);
  hexes[h].n[k] = v;
}

void Front::unite_sheets(U a, U b) {
  a = sheets.find(a), b = sheets.find(b);
  if (a == b) return;
  if (sheets.size[a] > sheets.size[b] || (sheets.size[a] == sheets.size[b] && a < b)) std::swap(a, b);
  sheets.parent[a] = b;
  sheets.size[b] += sheets.size[a];
  push(Op::SheetUnion, a, b);
  ++counters.sheet_merges;
}
void Front::unite_chords(U a, U b) {
  a = chords.find(a), b = chords.find(b);
  if (a == b) return;
  if (chords.size[a] > chords.size[b] || (chords.size[a] == chords.size[b] && a < b)) std::swap(a, b);
  chords.parent[a] = b;
  chords.size[b] += chords.size[a];
  push(Op::ChordUnion, a, b);
}

void Front::merge_node(U drop, U keep) {
  std::vector<U> fl = nodes[drop].faces;
  for (U g : fl) {
    set_face_node(g, index_in(g, drop), keep);
    nodes[keep].faces.push_back(g);
    push(Op::FaceListPush, keep);
  }
  for (U g : fl) list_erase(drop, g);
  std::vector<U> hl = nodes[drop].hexes;
  for (U h : hl) {
    for (int k = 0; k < 8; ++k)
      if (hexes[h].n[k] == drop) set_hex_node(h, k, keep);
    nodes[keep].hexes.push_back(h);
    push(Op::HexListPush, keep);
  }
  nodes[drop].alive = false;
  push(Op::NodeDead, drop);
}

bool Front::removable(U h) const {
  if (hex_dead[h]) return false;
  for (U f : hexes[h].face) {
    const FaceRec& r = faces[f];
    if (r.hex_in == h && !r.front) return false;
    if (r.hex_in != h && r.hex_out != h) return false;
  }
  return true;
}

void Front::remove_hex(U h) {
  HEXLOOM_ASSERT(removable(h), "weave front: hex is not removable");
  for (U f : hexes[h].face) {
    if (faces[f].hex_in == h) {
      leave_front(f);
    } else {
      set_hex_out(f, kNone);
      faces[f].front = true;
      ++front_faces;
      for (U v : faces[f].n) nodes[v].faces.push_back(f);
      push(Op::FaceReturn, f);  // undo pops the four list entries pushed here
    }
  }
  hex_dead[h] = true;
  push(Op::HexDead, h);
  for (U v : hexes[h].n) {
    auto& l = nodes[v].hexes;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (l[i] == h) {
        push(Op::HexListErase, v, static_cast<U>(i), h);
        l[i] = l.back();
        l.pop_back();
        break;
      }
    if (nodes[v].alive && nodes[v].hexes.empty() && nodes[v].faces.empty() && v >= num_surface_nodes) {
      nodes[v].alive = false;
      push(Op::NodeDead, v);
    }
  }
}

U Front::new_chord() {
  U c = chords.make();
  chords.size.back() = 0;  // weight = number of faces; a blind chord starts with none
  push(Op::ChordNew, c);
  return c;
}

std::string Front::verify() const {
  std::string out;
  auto bad = [&](const std::string& m) {
    if (out.size() < 4000) out += m + "\n";
  };
  std::size_t nf = 0;
  for (U f = 0; f < faces.size(); ++f) {
    const FaceRec& r = faces[f];
    if (!r.front) continue;
    ++nf;
    for (int k = 0; k < 4; ++k) {
      U v = r.n[k];
      if (!nodes[v].alive) bad("front face f" + std::to_string(f) + " uses dead node " + std::to_string(v));
      const auto& l = nodes[v].faces;
      if (std::count(l.begin(), l.end(), f) != 1)
        bad("front face f" + std::to_string(f) + " not listed once at node " + std::to_string(v));
      for (int j = 0; j < k; ++j)
        if (r.n[j] == v) bad("front face f" + std::to_string(f) + " repeats node " + std::to_string(v));
      // the edge n[k] -> n[k+1] must be used reversed by exactly one other front face
      U a = v, b = r.n[(k + 1) % 4];
      int rev = 0, same = 0;
      for (U g : nodes[a].faces) {
        if (g == f) continue;
        const auto& m = faces[g].n;
        for (int j = 0; j < 4; ++j) {
          if (m[j] == b && m[(j + 1) % 4] == a) ++rev;
          if (m[j] == a && m[(j + 1) % 4] == b) ++same;
        }
      }
      if (rev != 1 || same != 0)
        bad("front edge n" + std::to_string(a) + "-n" + std::to_string(b) + " of face f" + std::to_string(f) +
            ": " + std::to_string(rev) + " reversed and " + std::to_string(same) + " parallel neighbours");
    }
  }
  if (nf != front_faces) bad("front face count mismatch");
  for (U h = 0; h < hexes.size(); ++h) {
    if (hex_dead[h]) continue;
    // a knife repeats one node (two opposite corners of one face identified)
    const int repeats = repeated_nodes(h);
    if (repeats > 1) bad("hex h" + std::to_string(h) + " repeats " + std::to_string(repeats) + " nodes");
  }
  return out;
}

U Front::face_with_next(U v, U nxt) const {
  U found = kNone;
  for (U f : nodes[v].faces) {
    int k = index_in(f, v);
    if (faces[f].n[(k + 1) % 4] == nxt) {
      if (found != kNone) return kNone - 1;
      found = f;
    }
  }
  return found;
}

void Front::edge_not_in_face() {
  HEXLOOM_ASSERT(false, "weave front: edge not in face");
  std::abort();
}

void Front::hex_neighbors(U h, std::vector<U>& out) const {
  out.clear();
  for (U f : hexes[h].face)
    if (U o = hex_across(h, f); o != kNone) out.push_back(o);
}

bool Front::share_hex(U x, U y) const {
  const auto& hx = nodes[x].hexes;
  const auto& hy = nodes[y].hexes;
  for (U a : hx)
    for (U b : hy)
      if (a == b) return true;
  return false;
}

}  // namespace hexloom::weave::detail
