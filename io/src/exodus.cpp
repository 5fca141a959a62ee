// Exodus II through the SEACAS C API 6.02 (see ../shared/reference/exodus-api.md): 32-bit storage,
// int64 API, doubles, names up to 80 characters, DF = 1.0 on sets as CUBIT writes.
#include "hexloom/io/exodus.hpp"

#include <exodusII.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "hexloom/core/error.hpp"
#include "hexloom/io/element_types.hpp"

namespace hexloom::io {

namespace fs = std::filesystem;

std::size_t ExodusModel::num_elems() const {
  std::size_t n = 0;
  for (const auto& b : blocks) n += b.num_elems();
  return n;
}

namespace {
struct File {
  int id = -1;
  std::string path;
  ~File() {
    if (id >= 0) ex_close(id);
  }
  void check(int rc, const char* what) const {
    if (rc < 0) throw ExodusError(fmt::format("exodus {}: {} failed (code {})", path, what, rc));
  }
};

std::vector<char*> cstrs(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (auto& s : v) out.push_back(s.data());
  return out;
}
}  // namespace

void write_exodus(const ExodusModel& m, const std::string& path, bool overwrite) {
  fs::path p(path);
  std::error_code ec;
  fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw ExodusError(fmt::format("export {}: directory '{}' does not exist", path, dir.string()));
  if (fs::exists(p, ec) && !overwrite)
    throw ExodusError(fmt::format("export {}: file exists (add 'overwrite' to replace it)", path));
  if (m.coords.empty()) throw ExodusError(fmt::format("export {}: there is no mesh to export", path));
  std::string tmp = fmt::format("{}.tmp.{}", path, ::getpid());
  try {
    File f;
    f.path = path;
    int cpu = 8, io = 8;
    f.id = ex_create(tmp.c_str(), EX_CLOBBER, &cpu, &io);
    if (f.id < 0) throw ExodusError(fmt::format("export {}: cannot create file", path));
    f.check(ex_set_int64_status(f.id, EX_ALL_INT64_API), "set int64 API");
    f.check(ex_set_max_name_length(f.id, 80), "set name length");
    ex_init_params par;
    std::memset(&par, 0, sizeof par);
    std::snprintf(par.title, sizeof par.title, "%s", m.title.substr(0, 80).c_str());
    par.num_dim = m.dimension;
    par.num_nodes = static_cast<int64_t>(m.coords.size());
    par.num_elem = static_cast<int64_t>(m.num_elems());
    par.num_elem_blk = static_cast<int64_t>(m.blocks.size());
    par.num_node_sets = static_cast<int64_t>(m.node_sets.size());
    par.num_side_sets = static_cast<int64_t>(m.side_sets.size());
    f.check(ex_put_init_ext(f.id, &par), "put_init");

    std::vector<double> x, y, z;
    for (const Vec3& c : m.coords) {
      x.push_back(c.x);
      y.push_back(c.y);
      z.push_back(c.z);
    }
    f.check(ex_put_coord(f.id, x.data(), y.data(), m.dimension == 3 ? z.data() : nullptr), "put_coord");
    std::vector<std::string> cn{"x", "y", "z"};
    auto cnp = cstrs(cn);
    f.check(ex_put_coord_names(f.id, cnp.data()), "put_coord_names");

    for (const ExodusBlock& b : m.blocks) {
      // the 4-node tet is written "TETRA", the name every Exodus reader knows (meshio 5.3, Debian 12's, cannot
      // read "TETRA4", which SEACAS accepts too)
      const std::string topology = b.elem_type == "TETRA4" ? "TETRA" : b.elem_type;
      f.check(ex_put_block(f.id, EX_ELEM_BLOCK, b.id, topology.c_str(), static_cast<int64_t>(b.num_elems()),
                           b.nodes_per_elem, 0, 0, 0),
              "put_block");
      if (b.num_elems() > 0) f.check(ex_put_conn(f.id, EX_ELEM_BLOCK, b.id, b.conn.data(), nullptr, nullptr), "put_conn");
      if (!b.name.empty()) f.check(ex_put_name(f.id, EX_ELEM_BLOCK, b.id, b.name.c_str()), "put block name");
    }
    for (const ExodusNodeSet& s : m.node_sets) {
      auto n = static_cast<int64_t>(s.nodes.size());
      f.check(ex_put_set_param(f.id, EX_NODE_SET, s.id, n, n), "put nodeset param");
      if (n > 0) {
        f.check(ex_put_set(f.id, EX_NODE_SET, s.id, s.nodes.data(), nullptr), "put nodeset");
        std::vector<double> df(n, 1.0);
        f.check(ex_put_set_dist_fact(f.id, EX_NODE_SET, s.id, df.data()), "put nodeset df");
      }
      if (!s.name.empty()) f.check(ex_put_name(f.id, EX_NODE_SET, s.id, s.name.c_str()), "put nodeset name");
    }
    // distribution factors: one per node of each side (4 on a HEX8 face, 8 on a HEX20 face, 3 on a QUAD8 edge)
    std::vector<std::int64_t> block_end;  // file element number of the last element of each block
    for (const ExodusBlock& b : m.blocks)
      block_end.push_back((block_end.empty() ? 0 : block_end.back()) + static_cast<std::int64_t>(b.num_elems()));
    auto side_nodes = [&](std::int64_t elem, std::int64_t side) {
      auto it = std::lower_bound(block_end.begin(), block_end.end(), elem);
      int k = 0;
      if (it != block_end.end()) {
        const ExodusBlock& b = m.blocks[static_cast<std::size_t>(it - block_end.begin())];
        k = side_node_count(b.elem_type, b.nodes_per_elem, static_cast<int>(side));
      }
      return static_cast<int64_t>(k > 0 ? k : m.dimension == 3 ? 4 : 2);
    };
    for (const ExodusSideSet& s : m.side_sets) {
      auto n = static_cast<int64_t>(s.elems.size());
      int64_t ndf = 0;
      for (std::size_t i = 0; i < s.elems.size() && i < s.sides.size(); ++i) ndf += side_nodes(s.elems[i], s.sides[i]);
      f.check(ex_put_set_param(f.id, EX_SIDE_SET, s.id, n, ndf), "put sideset param");
      if (n > 0) {
        f.check(ex_put_set(f.id, EX_SIDE_SET, s.id, s.elems.data(), s.sides.data()), "put sideset");
        std::vector<double> df(ndf, 1.0);
        f.check(ex_put_set_dist_fact(f.id, EX_SIDE_SET, s.id, df.data()), "put sideset df");
      }
      if (!s.name.empty()) f.check(ex_put_name(f.id, EX_SIDE_SET, s.id, s.name.c_str()), "put sideset name");
    }
    if (!m.node_map.empty()) f.check(ex_put_id_map(f.id, EX_NODE_MAP, m.node_map.data()), "put node map");
    if (!m.elem_map.empty()) f.check(ex_put_id_map(f.id, EX_ELEM_MAP, m.elem_map.data()), "put elem map");
    if (!m.qa.empty()) {
      std::vector<std::array<std::string, 4>> qa = m.qa;
      std::vector<char*> rows(qa.size() * 4);
      for (std::size_t i = 0; i < qa.size(); ++i)
        for (int j = 0; j < 4; ++j) {
          qa[i][j] = qa[i][j].substr(0, 32);
          rows[i * 4 + j] = qa[i][j].data();
        }
      f.check(ex_put_qa(f.id, static_cast<int>(qa.size()), reinterpret_cast<char*(*)[4]>(rows.data())), "put_qa");
    }
    if (!m.info.empty()) {
      std::vector<std::string> info;
      for (auto& s : m.info) info.push_back(s.substr(0, 80));
      auto ip = cstrs(info);
      f.check(ex_put_info(f.id, static_cast<int>(info.size()), ip.data()), "put_info");
    }
    f.check(ex_close(f.id), "close");
    f.id = -1;
    fs::rename(tmp, p);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

ExodusModel read_exodus(const std::string& path) {
  ExodusModel m;
  File f;
  f.path = path;
  int cpu = 8, io = 0;
  float version = 0;
  f.id = ex_open(path.c_str(), EX_READ, &cpu, &io, &version);
  if (f.id < 0) throw ExodusError(fmt::format("cannot open exodus file {}", path));
  ex_set_int64_status(f.id, EX_ALL_INT64_API);
  int nlen = static_cast<int>(ex_inquire_int(f.id, EX_INQ_DB_MAX_USED_NAME_LENGTH));
  ex_set_max_name_length(f.id, std::max(nlen, 32));
  ex_init_params par;
  f.check(ex_get_init_ext(f.id, &par), "get_init");
  m.title = par.title;
  m.dimension = static_cast<int>(par.num_dim);
  std::vector<double> x(par.num_nodes), y(par.num_nodes), z(par.num_nodes, 0.0);
  if (par.num_nodes > 0) f.check(ex_get_coord(f.id, x.data(), y.data(), par.num_dim == 3 ? z.data() : nullptr), "get_coord");
  for (int64_t i = 0; i < par.num_nodes; ++i) m.coords.push_back({x[i], y[i], z[i]});
  auto name_of = [&](ex_entity_type t, int64_t id) {
    std::vector<char> buf(257, 0);
    ex_get_name(f.id, t, id, buf.data());
    return std::string(buf.data());
  };
  std::vector<int64_t> ids(par.num_elem_blk);
  if (par.num_elem_blk > 0) f.check(ex_get_ids(f.id, EX_ELEM_BLOCK, ids.data()), "get block ids");
  for (int64_t bid : ids) {
    ex_block blk;
    std::memset(&blk, 0, sizeof blk);
    blk.id = bid;
    blk.type = EX_ELEM_BLOCK;
    f.check(ex_get_block_param(f.id, &blk), "get_block_param");
    ExodusBlock b;
    b.id = static_cast<int>(bid);
    b.elem_type = blk.topology;
    b.nodes_per_elem = static_cast<int>(blk.num_nodes_per_entry);
    b.conn.resize(blk.num_entry * blk.num_nodes_per_entry);
    if (!b.conn.empty()) f.check(ex_get_conn(f.id, EX_ELEM_BLOCK, bid, b.conn.data(), nullptr, nullptr), "get_conn");
    b.name = name_of(EX_ELEM_BLOCK, bid);
    m.blocks.push_back(std::move(b));
  }
  std::vector<int64_t> nsids(par.num_node_sets);
  if (par.num_node_sets > 0) f.check(ex_get_ids(f.id, EX_NODE_SET, nsids.data()), "get nodeset ids");
  for (int64_t sid : nsids) {
    int64_t n = 0, ndf = 0;
    f.check(ex_get_set_param(f.id, EX_NODE_SET, sid, &n, &ndf), "get nodeset param");
    ExodusNodeSet s;
    s.id = static_cast<int>(sid);
    s.nodes.resize(n);
    if (n > 0) f.check(ex_get_set(f.id, EX_NODE_SET, sid, s.nodes.data(), nullptr), "get nodeset");
    s.name = name_of(EX_NODE_SET, sid);
    m.node_sets.push_back(std::move(s));
  }
  std::vector<int64_t> ssids(par.num_side_sets);
  if (par.num_side_sets > 0) f.check(ex_get_ids(f.id, EX_SIDE_SET, ssids.data()), "get sideset ids");
  for (int64_t sid : ssids) {
    int64_t n = 0, ndf = 0;
    f.check(ex_get_set_param(f.id, EX_SIDE_SET, sid, &n, &ndf), "get sideset param");
    ExodusSideSet s;
    s.id = static_cast<int>(sid);
    s.elems.resize(n);
    s.sides.resize(n);
    if (n > 0) f.check(ex_get_set(f.id, EX_SIDE_SET, sid, s.elems.data(), s.sides.data()), "get sideset");
    s.name = name_of(EX_SIDE_SET, sid);
    m.side_sets.push_back(std::move(s));
  }
  m.node_map.resize(par.num_nodes);
  if (par.num_nodes > 0) f.check(ex_get_id_map(f.id, EX_NODE_MAP, m.node_map.data()), "get node map");
  m.elem_map.resize(par.num_elem);
  if (par.num_elem > 0) f.check(ex_get_id_map(f.id, EX_ELEM_MAP, m.elem_map.data()), "get elem map");
  int nqa = static_cast<int>(ex_inquire_int(f.id, EX_INQ_QA));
  if (nqa > 0) {
    std::vector<std::array<char, 33>> buf(nqa * 4);
    std::vector<char*> rows(nqa * 4);
    for (int i = 0; i < nqa * 4; ++i) rows[i] = buf[i].data();
    f.check(ex_get_qa(f.id, reinterpret_cast<char*(*)[4]>(rows.data())), "get_qa");
    for (int i = 0; i < nqa; ++i) m.qa.push_back({rows[i * 4], rows[i * 4 + 1], rows[i * 4 + 2], rows[i * 4 + 3]});
  }
  int ninfo = static_cast<int>(ex_inquire_int(f.id, EX_INQ_INFO));
  if (ninfo > 0) {
    std::vector<std::array<char, 81>> buf(ninfo);
    std::vector<char*> rows(ninfo);
    for (int i = 0; i < ninfo; ++i) rows[i] = buf[i].data();
    f.check(ex_get_info(f.id, rows.data()), "get_info");
    for (auto* r : rows) m.info.emplace_back(r);
  }
  return m;
}

}  // namespace hexloom::io
