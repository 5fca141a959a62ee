#pragma once
/// @file vtk_export.hpp
/// Export of a hex mesh for ParaView: VTK XML unstructured grid (.vtu) or legacy VTK (.vtk), ASCII,
/// HEX8 cells (VTK_HEXAHEDRON = 12, same node order as hexloom/Exodus), with cell data
/// "scaled_jacobian" (hexloom::quality) and "volume_id" (hex owner), and point data "owner_dim"/"owner_id".
#include <string>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::primal {

/// Raised when a mesh file cannot be written; the message names the file.
struct ExportError : Error {
  using Error::Error;
};

struct VtkOptions {
  bool scaled_jacobian = true;  ///< write the "scaled_jacobian" cell array
  bool owners = true;           ///< write owner arrays
};

/// Write `.vtu` (XML) or `.vtk` (legacy), chosen by the extension of `path`. Throws ExportError.
void write_vtk(const HexMesh& m, const std::string& path, const VtkOptions& opt = {});
void write_vtu(const HexMesh& m, const std::string& path, const VtkOptions& opt = {});
void write_vtk_legacy(const HexMesh& m, const std::string& path, const VtkOptions& opt = {});

}  // namespace hexloom::primal
