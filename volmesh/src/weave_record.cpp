// The STC of a kept weave, built when `draw sheet` first asks for it (mesh_volumes.hpp, WeaveRecord).
#include "hexloom/volmesh/mesh_volumes.hpp"

#include "hexloom/core/error.hpp"

namespace hexloom::volmesh {

const weave::Stc& WeaveRecord::stc() const {
  if (!stc_) {
    if (!woven_ || !surface_) throw Error("weave record: neither an STC nor the woven hexes were kept");
    stc_ = std::make_shared<const weave::Stc>(weave::stc_of(*woven_, *surface_));
    woven_.reset();  // the STC holds what draw sheet needs
  }
  return *stc_;
}

void WeaveRecord::keep_for_stc(const HexMesh& woven, const QuadMesh& surface) {
  stc_.reset();
  woven_ = std::make_shared<const HexMesh>(woven);
  surface_ = std::make_shared<const QuadMesh>(surface);
}

void WeaveRecord::set_stc(weave::Stc stc) {
  stc_ = std::make_shared<const weave::Stc>(std::move(stc));
  woven_.reset();
  surface_.reset();
}

}  // namespace hexloom::volmesh
