#pragma once
// The format of a part file, named by its extension: the one rule that the
// readers, the supervisor, the catalogue and the fuzz harness share.
#include <algorithm>
#include <cctype>
#include <string>

namespace demold {

enum class FileFormat { kUnknown, kStep, kIges, kBrep, kStl, kObj, kPly, kOff };

/// The format of `path` by its extension, case-insensitive: .step/.stp,
/// .iges/.igs, .brep/.brp, .stl, .obj, .ply, .off; kUnknown otherwise
/// (tests/brep/test_errors.cpp, FileFormats).
inline FileFormat file_format_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return FileFormat::kUnknown;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == "step" || ext == "stp") return FileFormat::kStep;
  if (ext == "iges" || ext == "igs") return FileFormat::kIges;
  if (ext == "brep" || ext == "brp") return FileFormat::kBrep;
  if (ext == "stl") return FileFormat::kStl;
  if (ext == "obj") return FileFormat::kObj;
  if (ext == "ply") return FileFormat::kPly;
  if (ext == "off") return FileFormat::kOff;
  return FileFormat::kUnknown;
}

/// A B-rep format that OCCT reads.
inline bool is_brep_format(FileFormat f) {
  return f == FileFormat::kStep || f == FileFormat::kIges ||
         f == FileFormat::kBrep;
}

/// A mesh format that OpenMesh reads.
inline bool is_mesh_format(FileFormat f) {
  return f == FileFormat::kStl || f == FileFormat::kObj ||
         f == FileFormat::kPly || f == FileFormat::kOff;
}

/// The format's name as reports spell it ("step", "iges", "brep", "stl",
/// ...); "" for kUnknown.
inline const char* file_format_name(FileFormat f) {
  switch (f) {
    case FileFormat::kStep: return "step";
    case FileFormat::kIges: return "iges";
    case FileFormat::kBrep: return "brep";
    case FileFormat::kStl: return "stl";
    case FileFormat::kObj: return "obj";
    case FileFormat::kPly: return "ply";
    case FileFormat::kOff: return "off";
    case FileFormat::kUnknown: break;
  }
  return "";
}

}  // namespace demold
