#pragma once
// Writing VTK XML poly data (.vtp) for every tool that does (gencase's shapes, partvtk's parts,
// measuretool's points): binary, compressed, raw appended data with 64-bit block headers, and
// the write checked the way VTK reports failures (Write() may return 1 when the pipeline
// failed; the error code tells). A separate library (Breakwater::sph_vtk) so that only the
// tools that write VTK link it.

#include <string>

class vtkPolyData;

namespace sph {

enum class VtpCompressor { kZLib, kLz4 };

/// Writes `poly` to `file`. A failure is an IoError naming `reported_path` (the file the user
/// asked for, when `file` is its temporary), with the system's reason when there is one.
void write_vtp(const std::string& file, vtkPolyData* poly, VtpCompressor compressor,
               const std::string& reported_path);

/// Writes `poly` to a temporary beside `path` and renames it onto `path` when complete.
void write_vtp_atomically(const std::string& path, vtkPolyData* poly,
                          VtpCompressor compressor = VtpCompressor::kZLib);

}  // namespace sph
