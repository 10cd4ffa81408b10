// Reading a STEP, IGES or OCCT BREP file into one TopoDS_Shape, lengths in
// millimetres. Every way a file can be bad ends as a demold::Error with a
// one-line message naming the file; OCCT exceptions never escape.
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <Standard_OutOfMemory.hxx>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <new>
#include <sstream>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "brep/prepare.hpp"
#include "demold/file_format.hpp"

namespace demold {
namespace {

[[noreturn]] void fail_to_read(const std::string& path,
                               const std::string& reason) {
  throw Error(ErrorKind::kUnreadableFile,
              "cannot read '" + path + "': " + reason);
}

/// Throws kUnreadableFile unless `path` is a non-empty regular file we may
/// open: the OCCT readers give no useful reason for these cases.
void check_readable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) fail_to_read(path, "no such file");
  if (!fs::is_regular_file(status)) fail_to_read(path, "not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) fail_to_read(path, ec.message());
  if (size == 0) fail_to_read(path, "empty file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) fail_to_read(path, std::strerror(errno));
}

/// Sends std::cout to nowhere while alive: a few OCCT readers write there
/// directly, past the Message printers (BRepTools::Read: "File was not
/// written with this version of the topology"), and demold's stdout carries
/// its reports.
class SilencedStdout {
 public:
  SilencedStdout() : saved_(std::cout.rdbuf(&sink_)) {}
  ~SilencedStdout() { std::cout.rdbuf(saved_); }
  SilencedStdout(const SilencedStdout&) = delete;
  SilencedStdout& operator=(const SilencedStdout&) = delete;

 private:
  /// Accepts and drops every character.
  struct NullBuffer : std::streambuf {
    int overflow(int c) override { return traits_type::not_eof(c); }
  } sink_;
  std::streambuf* saved_;
};

/// Makes the XSTEP readers convert lengths to millimetres. The static only
/// exists once a reader (hence its controller) has been constructed.
void use_millimetres() {
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
}

TopoDS_Shape read_step(const std::string& path,
                       std::vector<std::string>& warnings) {
  STEPControl_Reader reader;
  use_millimetres();
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    fail_to_read(path, "not a valid STEP file");
  // Sets the unit on the model, which exists only once the file is read.
  reader.SetSystemLengthUnit(1.0);  // 1.0 = millimetre
  if (reader.NbRootsForTransfer() == 0)
    throw Error(ErrorKind::kNoSolid,
                "'" + path + "' holds no shape to transfer (no STEP roots)");
  const int roots = reader.NbRootsForTransfer();
  const int transferred = reader.TransferRoots();
  if (transferred < roots)
    warnings.push_back(std::to_string(roots - transferred) + " of " +
                       std::to_string(roots) +
                       " STEP roots could not be transferred");
  TopoDS_Shape shape;
  if (reader.NbShapes() > 0) shape = reader.OneShape();
  if (shape.IsNull())
    throw Error(ErrorKind::kNoSolid,
                "'" + path + "': no STEP root could be transferred to a shape");
  return shape;
}

}  // namespace

void warm_up_readers() {
  silence_occt_messages();
  STEPControl_Reader step;
  IGESControl_Reader iges;
  use_millimetres();
}

namespace {

TopoDS_Shape read_iges(const std::string& path,
                       std::vector<std::string>& warnings) {
  IGESControl_Reader reader;
  use_millimetres();
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    fail_to_read(path, "not a valid IGES file");
  if (reader.NbRootsForTransfer() == 0)
    throw Error(ErrorKind::kNoSolid,
                "'" + path + "' holds no shape to transfer (no IGES roots)");
  const int roots = reader.NbRootsForTransfer();
  const int transferred = reader.TransferRoots();
  if (transferred < roots)
    warnings.push_back(std::to_string(roots - transferred) + " of " +
                       std::to_string(roots) +
                       " IGES roots could not be transferred");
  TopoDS_Shape shape;
  if (reader.NbShapes() > 0) shape = reader.OneShape();
  if (shape.IsNull())
    throw Error(
        ErrorKind::kNoSolid,
        "'" + path + "': no IGES entity could be transferred to a shape");
  return shape;
}

// OCCT's BREP reader trusts the file's counts and loops on a stream that has
// failed, so a truncated file or a count such as "Curves 999999999" spins
// for minutes. The structure is checked first: every section's count fits
// in the lines that follow it, the TShapes section is there with room for
// its shapes, and the file ends with the root shape's reference ("+1 0").
// Tests: tests/fuzz/test_fuzz.cpp (Fuzz.TruncatedOrMiscountedBrepFails*).
void check_brep_structure(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  static const char* const kSections[] = {"Locations",
                                          "Curve2ds",
                                          "Curves",
                                          "Polygon3D",
                                          "PolygonOnTriangulations",
                                          "Surfaces",
                                          "Triangulations",
                                          "TShapes"};
  bool have_shapes = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::istringstream words(lines[i]);
    std::string name, rest;
    long long count = -1;
    if (!(words >> name >> count) || (words >> rest)) continue;
    const bool section = std::find(std::begin(kSections), std::end(kSections),
                                   name) != std::end(kSections);
    if (!section) continue;
    const long long remaining = static_cast<long long>(lines.size() - i - 1);
    // Each shape takes at least its type, its flags and its sub-shape list.
    const long long lines_each = name == "TShapes" ? 3 : 1;
    if (count < 0 || count > remaining / lines_each)
      fail_to_read(path, "not a valid BREP file (" + name + " " +
                             std::to_string(count) + " in " +
                             std::to_string(lines.size()) + " lines)");
    have_shapes |= name == "TShapes";
  }
  size_t last = lines.size();
  while (last > 0 &&
         lines[last - 1].find_first_not_of(" \t") == std::string::npos)
    --last;
  std::istringstream root(last > 0 ? lines[last - 1] : "");
  char sign = 0;
  long long index = 0, location = -1;
  std::string extra;
  const bool ends_with_root = (root >> sign >> index >> location) &&
                              (sign == '+' || sign == '-') && index > 0 &&
                              !(root >> extra);
  if (!have_shapes || !ends_with_root)
    fail_to_read(path, "not a valid BREP file (truncated: no " +
                           std::string(have_shapes ? "root shape at the end"
                                                   : "TShapes section") +
                           ")");
}

TopoDS_Shape read_brep(const std::string& path) {
  check_brep_structure(path);
  TopoDS_Shape shape;
  BRep_Builder builder;
  if (!BRepTools::Read(shape, path.c_str(), builder))
    fail_to_read(path, "not a valid BREP file");
  if (shape.IsNull()) fail_to_read(path, "the BREP file holds no shape");
  return shape;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

std::string format_of_path(const std::string& path) {
  const FileFormat format = file_format_of(path);
  if (is_brep_format(format)) return file_format_name(format);
  const std::string ext = lower_extension(path);
  fail_to_read(path, "unknown extension '" + ext +
                         "' (expected .step, .stp, .iges, .igs or .brep)");
}

TopoDS_Shape read_shape(const std::string& path, const std::string& format,
                        std::vector<std::string>& warnings) {
  check_readable(path);
  const SilencedStdout silenced;
  try {
    if (format == "step") return read_step(path, warnings);
    if (format == "iges") return read_iges(path, warnings);
    if (format == "brep") return read_brep(path);
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const Standard_OutOfMemory&) {
    throw std::bad_alloc();
  } catch (const Standard_Failure& failure) {
    fail_to_read(path,
                 std::string("OCCT failed: ") + failure.GetMessageString());
  } catch (const std::exception& e) {
    fail_to_read(path, e.what());
  }
  fail_to_read(path, "unknown format '" + format + "'");
}

}  // namespace demold
