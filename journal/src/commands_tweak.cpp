// Tweak commands: fillets and chamfers of curves (hexloom/geom/blends.hpp does the work).
#include <fmt/format.h>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/geom/blends.hpp"
#include "registry.hpp"

namespace hexloom::journal::detail {

namespace {

/// `fillet|chamfer radius <r>` after the curve ids, then run the blend on unmeshed volumes.
void blend_curves(Session& s, Args& a, const std::vector<int>& curves, int kind, const std::string& cmd) {
  a.expect("radius");
  const double r = a.number("radius");
  a.finish();
  std::vector<int> vols;
  for (int c : curves)
    for (int f : s.model.curve_surfaces(c))
      for (int v : s.model.surface_volumes(f)) vols.push_back(v);
  require_unmeshed(s, vols, cmd);
  for (int c : curves)
    if (s.mesh.is_meshed(GeomRef::curve(c)))
      throw JournalError(fmt::format("{}: curve {} is meshed; 'delete mesh' first", cmd, c));
  auto changed = kind == 0 ? geom::fillet_curves(s.model, curves, r) : geom::chamfer_curves(s.model, curves, r);
  log::info("geom", "{} curve{} in volume{} {}", kind == 0 ? "Filleted" : "Chamfered", curves.size() == 1 ? "" : "s",
            changed.size() == 1 ? "" : "s", id_list(changed));
}

}  // namespace

void register_tweak_commands(std::vector<CommandDef>& t) {
  t.push_back({{"tweak", "curve"}, "tweak curve <ids> {fillet|chamfer} radius <r>",
               "Round (fillet, constant radius r) or cut (symmetric chamfer, distance r on both faces) edges of "
               "solids. Each volume keeps its id; the new faces get the next surface ids; the curves vanish. A "
               "radius larger than the surfaces next to the curves allow is an error naming the curves.",
               [](Session& s, Args& a, const EntityList*) {
                 EntityList e = s.parse_ids(a, geom::EntityType::Curve);
                 int k = a.choose({"fillet", "chamfer"});
                 if (k < 0) a.unexpected("fillet or chamfer");
                 blend_curves(s, a, e.ids, k, k == 0 ? "tweak curve fillet" : "tweak curve chamfer");
               }});
  t.push_back({{"modify", "curve"}, "modify curve <ids> blend radius <r>",
               "Same as `tweak curve <ids> fillet radius <r>`.", [](Session& s, Args& a, const EntityList*) {
                 EntityList e = s.parse_ids(a, geom::EntityType::Curve);
                 a.expect("blend");
                 blend_curves(s, a, e.ids, 0, "modify curve blend");
               }});
}

}  // namespace hexloom::journal::detail
