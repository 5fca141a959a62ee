// geom::Model CAD exchange: STEP / IGES / BREP import (healing, units) and export (temp file + rename).
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "hexloom/core/log.hpp"
#include "model_impl.hpp"

namespace hexloom::geom {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

CadFormat format_of(const std::string& path, CadFormat f, const char* cmd) {
  if (f != CadFormat::Auto) return f;
  std::string ext = upper(std::filesystem::path(path).extension().string());
  if (ext == ".STEP" || ext == ".STP") return CadFormat::Step;
  if (ext == ".IGES" || ext == ".IGS") return CadFormat::Iges;
  if (ext == ".BREP" || ext == ".BRP") return CadFormat::Brep;
  throw GeometryError(fmt::format("{}: cannot tell the format of '{}' from its extension", cmd, path));
}

/// Normalise a unit name to the Interface_Static enum (MM, INCH, M, CM, FT, UM, KM, MIL, MI, UIN); factor in mm.
std::pair<std::string, double> unit_info(std::string u) {
  u = upper(u);
  struct U { const char* names[4]; const char* key; double mm; };
  static const U table[] = {
      {{"MM", "MILLIMETRE", "MILLIMETER", "MILLI METRE"}, "MM", 1.0},
      {{"INCH", "IN", "INCHES", ""}, "INCH", 25.4},
      {{"M", "METRE", "METER", ""}, "M", 1000.0},
      {{"CM", "CENTIMETRE", "CENTIMETER", "CENTI METRE"}, "CM", 10.0},
      {{"FT", "FOOT", "FEET", ""}, "FT", 304.8},
      {{"UM", "MICRON", "MICROMETRE", "MICRO METRE"}, "UM", 1e-3},
      {{"KM", "KILOMETRE", "KILOMETER", "KILO METRE"}, "KM", 1e6},
      {{"MIL", "MILS", "", ""}, "MIL", 0.0254},
      {{"MI", "MILE", "MILES", ""}, "MI", 1609344.0},
      {{"UIN", "MICROINCH", "", ""}, "UIN", 25.4e-6},
  };
  for (const U& t : table)
    for (const char* n : t.names)
      if (*n && u == n) return {t.key, t.mm};
  return {u, 1.0};
}

/// Some OCCT readers write straight to std::cout (BRepTools_ShapeSet "Not a ... table"): mute it meanwhile.
class MuteStdStreams {
 public:
  MuteStdStreams() : out_(std::cout.rdbuf(null_.rdbuf())), err_(std::cerr.rdbuf(null_.rdbuf())) {}
  ~MuteStdStreams() {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }
  MuteStdStreams(const MuteStdStreams&) = delete;
  MuteStdStreams& operator=(const MuteStdStreams&) = delete;

 private:
  std::ostringstream null_;
  std::streambuf* out_;
  std::streambuf* err_;
};

}  // namespace

ImportResult Model::import_file(const std::string& path, const ImportOptions& opt) {
  Impl& m = *impl_;
  if (!std::filesystem::is_regular_file(path)) throw GeometryError(fmt::format("import: file '{}' not found", path));
  CadFormat f = format_of(path, opt.format, "import");
  ImportResult res;
  TopoDS_Shape shape;
  MuteStdStreams mute;
  try {
    STEPControl_Controller::Init();  // registers the xstep/step parameters (SetCVal is a no-op before)
    IGESControl_Controller::Init();
    Interface_Static::SetCVal("xstep.cascade.unit", "MM");  // P9: read in mm, then scale to the file's unit
    if (f == CadFormat::Step) {
      STEPControl_Reader r;
      if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
        throw GeometryError(fmt::format("import: '{}' is not a readable STEP file", path));
      TColStd_SequenceOfAsciiString lu, au, su;
      r.FileUnits(lu, au, su);
      res.unit = lu.IsEmpty() ? "MM" : lu.Value(1).ToCString();
      if (r.TransferRoots() <= 0 || (shape = r.OneShape()).IsNull())  // P18
        throw GeometryError(fmt::format("import: '{}' holds no B-rep geometry", path));
    } else if (f == CadFormat::Iges) {
      IGESControl_Controller::Init();
      IGESControl_Reader r;
      if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
        throw GeometryError(fmt::format("import: '{}' is not a readable IGES file", path));
      Handle(IGESData_IGESModel) im = r.IGESModel();
      if (!im.IsNull()) {
        const IGESData_GlobalSection& gs = im->GlobalSection();
        if (!gs.UnitName().IsNull()) res.unit = gs.UnitName()->ToCString();
      }
      if (r.TransferRoots() <= 0 || (shape = r.OneShape()).IsNull())
        throw GeometryError(fmt::format("import: '{}' holds no B-rep geometry", path));
    } else {
      BRep_Builder bb;
      if (!BRepTools::Read(shape, path.c_str(), bb) || shape.IsNull())
        throw GeometryError(fmt::format("import: '{}' is not a readable BREP file", path));
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("import: '{}': {}", path, e.GetMessageString()));
  }
  double mm = 1.0;
  if (!res.unit.empty()) {
    auto [key, factor] = unit_info(res.unit);
    res.unit = key;
    mm = factor;
  }
  res.unit_to_mm = mm;
  try {
    if (opt.heal) {
      ShapeFix_Shape fix(shape);
      fix.Perform();
      shape = fix.Shape();
    }
    if (std::abs(mm - 1.0) > 1e-12) {  // keep the numbers of the file (CUBIT has no units)
      gp_Trsf t;
      t.SetScale(gp_Pnt(0, 0, 0), 1.0 / mm);
      shape = BRepBuilderAPI_Transform(shape, t, Standard_True).Shape();
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("import: '{}': healing failed: {}", path, e.GetMessageString()));
  }
  std::vector<TopoDS_Shape> sols = solids_of(shape);
  TopTools_IndexedMapOfShape used;
  for (const auto& s : sols) TopExp::MapShapes(s, TopAbs_FACE, used);
  std::vector<TopoDS_Shape> loose;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next())
    if (!used.Contains(ex.Current())) loose.push_back(ex.Current());
  if (!loose.empty() && opt.heal) {  // P12: loose IGES faces -> sew into solids
    BBox b = shape_bbox(shape, false);
    TopoDS_Shape s = solid_from_faces(loose, std::max(1e-6, 1e-6 * b.diagonal()));
    if (!s.IsNull()) {
      sols.push_back(s);
      TopTools_IndexedMapOfShape sf;
      TopExp::MapShapes(s, TopAbs_FACE, sf);
      res.unused_faces = std::max(0, int(loose.size()) - sf.Extent());
    } else {
      res.unused_faces = int(loose.size());
    }
  } else {
    res.unused_faces = int(loose.size());
  }
  if (res.unused_faces > 0)
    log::warn("geom", "import '{}': {} face(s) do not bound a solid and were skipped", path, res.unused_faces);
  if (sols.empty()) throw GeometryError(fmt::format("import: '{}' holds no solid", path));
  if (!res.unit.empty()) {
    if (!m.unit.empty() && m.unit != res.unit)
      log::warn("geom", "import '{}': file unit {} differs from the model unit {}; numbers are kept as in the file",
                path, res.unit, m.unit);
    if (m.unit.empty()) m.unit = res.unit;
  }
  CopySet cs;  // files may share faces between solids: keep the independent-topology invariant
  for (const auto& s : sols) cs.add(s);
  for (const auto& s : cs.solids()) {
    int v = m.add_solid(s);
    res.volumes.push_back(v);
    res.bodies.push_back(m.vols.at(v).body);
  }
  return res;
}

void Model::export_file(const std::string& path, const std::vector<int>& vin, const ExportOptions& opt) {
  Impl& m = *impl_;
  std::vector<int> vols = vin.empty() ? ids(EntityType::Volume) : vin;
  if (vols.empty()) throw GeometryError(fmt::format("export: no volume to write to '{}'", path));
  m.check_volumes(vols, "export");
  CadFormat f = format_of(path, opt.format, "export");
  if (std::filesystem::exists(path) && !opt.overwrite)
    throw GeometryError(fmt::format("export: file '{}' exists (use overwrite)", path));
  BRep_Builder bb;
  TopoDS_Compound comp;
  bb.MakeCompound(comp);
  for (int v : vols) bb.Add(comp, m.solid(v));
  std::string tmp = path + fmt::format(".tmp{}", ::getpid());
  std::string unit = !opt.unit.empty() ? unit_info(opt.unit).first : (m.unit.empty() ? "MM" : m.unit);
  bool ok = false;
  MuteStdStreams mute;
  try {
    STEPControl_Controller::Init();
    IGESControl_Controller::Init();
    // OCCT works in mm and converts to the file unit on writing: give it the model numbers scaled to mm so the
    // file holds the model's numbers labelled with `unit` (the IGES writer ignores xstep.cascade.unit)
    TopoDS_Shape out = comp;
    const double mm = unit_info(unit).second;
    if (f != CadFormat::Brep && std::abs(mm - 1.0) > 1e-12) {
      gp_Trsf t;
      t.SetScale(gp_Pnt(0, 0, 0), mm);
      out = BRepBuilderAPI_Transform(comp, t, Standard_True).Shape();
    }
    Interface_Static::SetCVal("xstep.cascade.unit", "MM");
    if (f == CadFormat::Step) {
      Interface_Static::SetCVal("write.step.schema", "AP214IS");
      Interface_Static::SetCVal("write.step.unit", unit.c_str());
      STEPControl_Writer w;
      ok = w.Transfer(out, STEPControl_AsIs) == IFSelect_RetDone && w.Write(tmp.c_str()) == IFSelect_RetDone;
    } else if (f == CadFormat::Iges) {
      IGESControl_Writer w(unit == "INCH" ? "IN" : unit.c_str(), opt.iges_surfaces ? 0 : 1);
      ok = w.AddShape(out);
      w.ComputeModel();
      ok = ok && w.Write(tmp.c_str());
    } else {
      ok = BRepTools::Write(comp, tmp.c_str());
    }
  } catch (const Standard_Failure& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw GeometryError(fmt::format("export: '{}': {}", path, e.GetMessageString()));
  }
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    throw GeometryError(fmt::format("export: writing '{}' failed", path));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw GeometryError(fmt::format("export: cannot rename the temporary file to '{}'", path));
  }
}

std::string Model::model_unit() const { return impl_->unit; }

}  // namespace hexloom::geom
