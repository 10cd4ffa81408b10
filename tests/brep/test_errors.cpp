// Bad input never crashes: every kind of unusable file is a demold::Error
// of the right kind, and shells are turned into solids when they can
// be.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <fstream>
#include <optional>
#include <random>
#include <string>

#include "brep/prepare.hpp"
#include "demold/brep.hpp"
#include "demold/file_format.hpp"
#include "test_shapes.hpp"

namespace demold {
namespace {

using test::TempDir;

/// The kind of error load_part fails with, or none when it succeeds.
std::optional<ErrorKind> load_error(const std::string& path,
                                    const LoadParams& params = {},
                                    std::string* message = nullptr) {
  try {
    load_part(path, params);
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.kind();
  }
  return std::nullopt;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string random_bytes(size_t n, unsigned seed) {
  std::mt19937 engine(seed);
  std::string bytes(n, '\0');
  for (char& c : bytes) c = static_cast<char>(engine() & 0xff);
  return bytes;
}

/// The shell of a 10 mm box, as a shell, without its solid.
TopoDS_Shell box_shell() {
  TopExp_Explorer it(test::make_box(10, 10, 10), TopAbs_SHELL);
  return TopoDS::Shell(it.Current());
}

TEST(LoadErrors, MissingFile) {
  std::string message;
  EXPECT_EQ(load_error("/nonexistent/dir/part.step", {}, &message),
            ErrorKind::kUnreadableFile);
  EXPECT_NE(message.find("cannot read '/nonexistent/dir/part.step'"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(LoadErrors, DirectoryIsUnreadable) {
  TempDir dir;
  std::filesystem::create_directory(dir.file("x.step"));
  EXPECT_EQ(load_error(dir.file("x.step")), ErrorKind::kUnreadableFile);
}

TEST(LoadErrors, EmptyFile) {
  TempDir dir;
  for (const char* name : {"empty.step", "empty.iges", "empty.brep"}) {
    write_bytes(dir.file(name), "");
    EXPECT_EQ(load_error(dir.file(name)), ErrorKind::kUnreadableFile) << name;
  }
}

TEST(LoadErrors, UnknownExtension) {
  TempDir dir;
  write_bytes(dir.file("part.stl"), "solid x\nendsolid x\n");
  write_bytes(dir.file("noextension"), "ISO-10303-21;");
  EXPECT_EQ(load_error(dir.file("part.stl")), ErrorKind::kUnreadableFile);
  EXPECT_EQ(load_error(dir.file("noextension")), ErrorKind::kUnreadableFile);
}

TEST(LoadErrors, RandomBytesDoNotCrash) {
  TempDir dir;
  int i = 0;
  for (const char* name : {"junk.step", "junk.stp", "junk.iges", "junk.brep"})
    for (size_t size : {7u, 4096u}) {
      const std::string path = dir.file(std::to_string(i) + name);
      write_bytes(path, random_bytes(size, 1234 + i++));
      testing::internal::CaptureStdout();
      const std::optional<ErrorKind> code = load_error(path);
      const std::string printed = testing::internal::GetCapturedStdout();
      EXPECT_TRUE(code == ErrorKind::kUnreadableFile ||
                  code == ErrorKind::kNoSolid)
          << path << ": " << (code ? error_kind_name(*code) : "ok");
      EXPECT_EQ(printed, "") << "OCCT printed on stdout";
    }
}

TEST(LoadErrors, TruncatedStep) {
  TempDir dir;
  const std::string good = dir.file("good.step");
  test::write_shape(test::make_box(1, 2, 3), good);
  std::ifstream in(good, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  write_bytes(dir.file("cut.step"), text.substr(0, text.size() / 2));
  const std::optional<ErrorKind> code = load_error(dir.file("cut.step"));
  EXPECT_TRUE(code == ErrorKind::kUnreadableFile || code == ErrorKind::kNoSolid)
      << (code ? error_kind_name(*code) : "ok");
}

TEST(LoadErrors, OpenShellIsNoSolid) {
  TempDir dir;
  // Five faces of a box: an open shell that no sewing can close.
  TopoDS_Shell shell;
  BRep_Builder builder;
  builder.MakeShell(shell);
  int n = 0;
  for (TopExp_Explorer it(box_shell(), TopAbs_FACE); it.More(); it.Next())
    if (n++ < 5) builder.Add(shell, it.Current());
  test::write_shape(shell, dir.file("open.brep"));
  std::string message;
  EXPECT_EQ(load_error(dir.file("open.brep"), {}, &message),
            ErrorKind::kNoSolid);
  EXPECT_NE(message.find("open shell"), std::string::npos) << message;
}

TEST(LoadErrors, ClosedShellBecomesSolid) {
  TempDir dir;
  test::write_shape(box_shell(), dir.file("shell.brep"));
  const LoadResult result = load_part(dir.file("shell.brep"));
  ASSERT_EQ(result.solids.size(), 1u);
  EXPECT_EQ(result.solids[0].faces.size(), 6u);
  EXPECT_NEAR(test::mesh_volume(result.solids[0].mesh), 1000, 10);
  EXPECT_EQ(result.solids[0].graph.edges.size(), 12u);
  EXPECT_FALSE(result.warnings.empty());
}

TEST(LoadErrors, InsideOutClosedShellBecomesOutwardSolid) {
  TempDir dir;
  TopoDS_Shape shell = box_shell();
  shell.Reverse();
  test::write_shape(shell, dir.file("reversed.brep"));
  const LoadResult result = load_part(dir.file("reversed.brep"));
  ASSERT_EQ(result.solids.size(), 1u);
  EXPECT_NEAR(test::mesh_volume(result.solids[0].mesh), 1000, 10);
  for (const GraphEdge& e : result.solids[0].graph.edges)
    EXPECT_EQ(e.convexity, Convexity::kConvex);
}

TEST(LoadErrors, FreeFacesAreSewn) {
  TempDir dir;
  TopoDS_Compound faces;
  BRep_Builder builder;
  builder.MakeCompound(faces);
  for (TopExp_Explorer it(box_shell(), TopAbs_FACE); it.More(); it.Next())
    builder.Add(faces, it.Current());
  test::write_shape(faces, dir.file("faces.brep"));
  const LoadResult result = load_part(dir.file("faces.brep"));
  ASSERT_EQ(result.solids.size(), 1u);
  EXPECT_EQ(result.solids[0].faces.size(), 6u);
  EXPECT_NEAR(test::mesh_volume(result.solids[0].mesh), 1000, 10);
}

TEST(LoadErrors, WireOnlyIsNoSolid) {
  TempDir dir;
  const TopoDS_Shape wire =
      BRepBuilderAPI_MakePolygon(gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0),
                                 gp_Pnt(1, 1, 0), true)
          .Shape();
  test::write_shape(wire, dir.file("wire.brep"));
  EXPECT_EQ(load_error(dir.file("wire.brep")), ErrorKind::kNoSolid);
}

TEST(FormatOfPath, ByExtensionInAnyCase) {
  EXPECT_EQ(format_of_path("a/b.STEP"), "step");
  EXPECT_EQ(format_of_path("b.Stp"), "step");
  EXPECT_EQ(format_of_path("b.IGS"), "iges");
  EXPECT_EQ(format_of_path("b.iges"), "iges");
  EXPECT_EQ(format_of_path("b.brep"), "brep");
  EXPECT_THROW(format_of_path("b.step.gz"), Error);
}

TEST(FileFormats, OneRuleForEveryReader) {
  EXPECT_EQ(file_format_of("dir/part.BRP"), FileFormat::kBrep);
  EXPECT_EQ(file_format_of("scan.Stl"), FileFormat::kStl);
  EXPECT_EQ(file_format_of("m.obj"), FileFormat::kObj);
  EXPECT_EQ(file_format_of("m.PLY"), FileFormat::kPly);
  EXPECT_EQ(file_format_of("m.off"), FileFormat::kOff);
  // A dot in a folder's name is no extension.
  EXPECT_EQ(file_format_of("v1.2/part"), FileFormat::kUnknown);
  EXPECT_EQ(file_format_of("part.step.gz"), FileFormat::kUnknown);
  EXPECT_TRUE(is_brep_format(file_format_of("a.igs")));
  EXPECT_FALSE(is_brep_format(file_format_of("a.stl")));
  EXPECT_TRUE(is_mesh_format(file_format_of("a.stl")));
  EXPECT_FALSE(is_mesh_format(file_format_of("a.step")));
  EXPECT_STREQ(file_format_name(FileFormat::kIges), "iges");
  EXPECT_STREQ(file_format_name(FileFormat::kUnknown), "");
}

}  // namespace
}  // namespace demold
