// Reading meshes (mesh/): small meshes written with OpenMesh in every
// format, the safe repairs and their warnings, patches and fitted surfaces,
// the patch graph, the tagged mesh export. OpenMesh only (no OCCT here).
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "demold/error.hpp"
#include "demold/mesh.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;
using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

fs::path temp_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("demold_mesh_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

/// A soup: points and triangles, written with OpenMesh.
struct Soup {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

Soup cube(double s) {
  Soup c;
  for (int i = 0; i < 8; ++i)
    c.points.push_back({(i & 1) * s, ((i >> 1) & 1) * s, ((i >> 2) & 1) * s});
  // Outward winding, two triangles a side.
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    c.triangles.push_back({f[0], f[1], f[2]});
    c.triangles.push_back({f[0], f[2], f[3]});
  }
  return c;
}

/// A closed cylinder about z: `n` segments, caps as fans about their centre.
Soup cylinder(double r, double h, int n) {
  Soup c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    c.points.push_back({r * std::cos(a), r * std::sin(a), 0});
    c.points.push_back({r * std::cos(a), r * std::sin(a), h});
  }
  const int bottom = 2 * n, top = 2 * n + 1;
  c.points.push_back({0, 0, 0});
  c.points.push_back({0, 0, h});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    c.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    c.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
    c.triangles.push_back({bottom, 2 * j, 2 * i});
    c.triangles.push_back({top, 2 * i + 1, 2 * j + 1});
  }
  return c;
}

/// A cone about z, apex at (0, 0, h), base circle of radius r at z = 0.
Soup cone(double r, double h, int n) {
  Soup c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    c.points.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  c.points.push_back({0, 0, h});
  c.points.push_back({0, 0, 0});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    c.triangles.push_back({i, j, n});
    c.triangles.push_back({n + 1, j, i});
  }
  return c;
}

/// A UV sphere of radius r (poles as fans).
Soup sphere(double r, int rings, int segments) {
  Soup c;
  c.points.push_back({0, 0, r});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double t = M_PI * i / rings, p = 2 * M_PI * j / segments;
      c.points.push_back({r * std::sin(t) * std::cos(p),
                          r * std::sin(t) * std::sin(p), r * std::cos(t)});
    }
  c.points.push_back({0, 0, -r});
  const int south = static_cast<int>(c.points.size()) - 1;
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + j % segments; };
  for (int j = 0; j < segments; ++j) {
    c.triangles.push_back({0, at(1, j), at(1, j + 1)});
    c.triangles.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  }
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      c.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      c.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return c;
}

/// Writes a soup with OpenMesh (as one face-vertex mesh; `split` gives every
/// triangle its own vertices, as a soup exporter does).
void write(const Soup& s, const fs::path& path, bool binary = true,
           bool split = false) {
  Mesh m;
  std::vector<Mesh::VertexHandle> vh;
  for (const Vec3& p : s.points)
    vh.push_back(m.add_vertex(Mesh::Point(p.x, p.y, p.z)));
  for (const auto& t : s.triangles) {
    if (split) {
      Mesh::VertexHandle c[3];
      for (int k = 0; k < 3; ++k) {
        const Mesh::Point p = m.point(vh[t[k]]);
        c[k] = m.add_vertex(p);
      }
      m.add_face(c[0], c[1], c[2]);
    } else {
      ASSERT_TRUE(m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid());
    }
  }
  OpenMesh::IO::Options o;
  if (binary) o += OpenMesh::IO::Options::Binary;
  ASSERT_TRUE(OpenMesh::IO::write_mesh(m, path.string(), o)) << path;
}

/// An ASCII STL written by hand (any winding, any defect).
void write_ascii_stl(const Soup& s, const fs::path& path) {
  std::ofstream out(path);
  out << "solid t\n";
  for (const auto& t : s.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = s.points[t[k]];
      out << "vertex " << p.x << " " << p.y << " " << p.z << "\n";
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid t\n";
}

bool has_warning(const LoadResult& r, const std::string& text) {
  for (const std::string& w : r.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

/// Every patch's outward normal points away from the part's centre (a
/// convex part).
void expect_outward(const PartData& part) {
  const Vec3 c = (part.bbox.lo + part.bbox.hi) * 0.5;
  for (const FaceData& f : part.faces)
    for (size_t k = 0; k < f.triangles.size(); ++k)
      EXPECT_GT(dot(f.triangle_normals[k],
                    part.mesh.triangle_centroid(f.triangles[k]) - c),
                0)
          << "face " << f.id;
}

TEST(MeshRead, EveryFormatGivesTheCubesSixPlanes) {
  const fs::path d = temp_dir();
  const Soup c = cube(10);
  std::vector<fs::path> files = {d / "c.stl", d / "c.obj",  d / "c.ply",
                                 d / "c.off", d / "ca.stl", d / "ca.ply"};
  for (size_t i = 0; i < files.size(); ++i) write(c, files[i], i < 4);
  write(c, d / "upper.STL");
  files.push_back(d / "upper.STL");
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    ASSERT_TRUE(is_mesh_path(f.string()));
    const LoadResult r = load_mesh(f.string());
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    ASSERT_EQ(r.solids.size(), 1u);
    const PartData& p = r.solids[0];
    ASSERT_EQ(p.faces.size(), 6u);
    double area = 0;
    for (const FaceData& face : p.faces) {
      EXPECT_EQ(face.surface, SurfaceType::kPlane);
      EXPECT_NEAR(face.area, 100, 1e-9);
      EXPECT_GT(face.samples.size(), 12u);
      area += face.area;
    }
    EXPECT_NEAR(area, 600, 1e-9);
    // Twelve edges, each convex at 90 degrees, between 8 corners.
    ASSERT_EQ(p.graph.edges.size(), 12u);
    for (const GraphEdge& e : p.graph.edges) {
      EXPECT_EQ(e.convexity, Convexity::kConvex);
      EXPECT_NEAR(e.angle_deg, 90, 1e-6);
      EXPECT_NE(e.v1, e.v2);
    }
    EXPECT_EQ(p.vertex_points.size(), 8u);
    expect_outward(p);
  }
  EXPECT_FALSE(is_mesh_path("part.step"));
}

TEST(MeshRead, FitsCylinderConeAndSphereWithAxisAndRadius) {
  const fs::path d = temp_dir();
  write(cylinder(5, 20, 64), d / "cyl.stl");
  const LoadResult rc = load_mesh((d / "cyl.stl").string());
  const PartData& c = rc.solids.at(0);
  ASSERT_EQ(c.faces.size(), 3u);
  int cylinders = 0;
  for (const FaceData& f : c.faces) {
    if (f.surface != SurfaceType::kCylinder) {
      EXPECT_EQ(f.surface, SurfaceType::kPlane);
      continue;
    }
    ++cylinders;
    EXPECT_NEAR(f.fit.radius, 5, 1e-4);
    EXPECT_NEAR(std::abs(f.fit.axis.z), 1, 1e-9);
    EXPECT_NEAR(std::hypot(f.fit.origin.x, f.fit.origin.y), 0, 1e-6);
  }
  EXPECT_EQ(cylinders, 1);
  // Two circles, each a closed arc on one vertex of its own, convex.
  ASSERT_EQ(c.graph.edges.size(), 2u);
  for (const GraphEdge& e : c.graph.edges) {
    EXPECT_EQ(e.v1, e.v2);
    EXPECT_EQ(e.convexity, Convexity::kConvex);
    EXPECT_GE(e.polyline.size(), 8u);
  }
  expect_outward(c);

  write(cone(10, 10, 64), d / "cone.off");
  const PartData k = load_mesh((d / "cone.off").string()).solids.at(0);
  ASSERT_EQ(k.faces.size(), 2u);
  const FaceData& side =
      k.faces[0].surface == SurfaceType::kCone ? k.faces[0] : k.faces[1];
  ASSERT_EQ(side.surface, SurfaceType::kCone);
  EXPECT_NEAR(side.fit.half_angle_deg, 45, 1e-3);
  EXPECT_NEAR(norm(side.fit.origin - Vec3{0, 0, 10}), 0, 1e-4);
  EXPECT_NEAR(side.fit.axis.z, -1, 1e-9);  // from the apex into the cone

  write(sphere(7, 24, 48), d / "sphere.ply");
  const PartData s = load_mesh((d / "sphere.ply").string()).solids.at(0);
  ASSERT_EQ(s.faces.size(), 1u);
  EXPECT_EQ(s.faces[0].surface, SurfaceType::kSphere);
  EXPECT_NEAR(s.faces[0].fit.radius, 7, 1e-4);
  EXPECT_TRUE(s.graph.edges.empty());
  expect_outward(s);
}

TEST(MeshRead, PatchAngleDecidesWhatIsOneFace) {
  const fs::path d = temp_dir();
  // 8 segments: neighbouring side facets meet at 45 degrees.
  write(cylinder(5, 20, 8), d / "prism.stl");
  EXPECT_EQ(load_mesh((d / "prism.stl").string()).solids.at(0).faces.size(),
            10u);
  MeshParams wide;
  wide.patch_angle_deg = 50;
  const PartData p =
      load_mesh((d / "prism.stl").string(), {}, wide).solids.at(0);
  ASSERT_EQ(p.faces.size(), 3u);
}

TEST(MeshRead, RepairsWindingAndInsideOutShells) {
  const fs::path d = temp_dir();
  Soup c = cube(10);
  std::swap(c.triangles[3][1], c.triangles[3][2]);  // one facet flipped
  write_ascii_stl(c, d / "flipped.stl");
  const LoadResult r = load_mesh((d / "flipped.stl").string());
  EXPECT_TRUE(has_warning(r, "flipped normals: 1 triangles"))
      << r.warnings.size();
  EXPECT_EQ(r.solids.at(0).faces.size(), 6u);
  expect_outward(r.solids.at(0));

  Soup inside_out = cube(10);
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  write_ascii_stl(inside_out, d / "inside_out.stl");
  const LoadResult io = load_mesh((d / "inside_out.stl").string());
  EXPECT_TRUE(has_warning(io, "closed shells faced inwards"));
  expect_outward(io.solids.at(0));
}

TEST(MeshRead, MergesTheVerticesOfASoup) {
  const fs::path d = temp_dir();
  write(cylinder(5, 20, 32), d / "soup.obj", false, true);
  const LoadResult r = load_mesh((d / "soup.obj").string());
  EXPECT_TRUE(has_warning(r, "merged")) << r.warnings.size();
  ASSERT_EQ(r.solids.at(0).faces.size(), 3u);
  expect_outward(r.solids.at(0));
}

TEST(MeshRead, OpenMeshBoundsNoVolumeButASmallHoleIsAWarning) {
  const fs::path d = temp_dir();
  Soup lidless = cube(10);
  lidless.triangles.resize(10);  // one side missing
  write_ascii_stl(lidless, d / "open.stl");
  try {
    load_mesh((d / "open.stl").string());
    FAIL() << "an open box loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNoSolid);
    EXPECT_NE(std::string(e.what()).find("bounds no volume"),
              std::string::npos);
  }
  Soup s = sphere(10, 40, 80);
  s.triangles.erase(s.triangles.begin() + 500);
  write_ascii_stl(s, d / "pinhole.stl");
  const LoadResult r = load_mesh((d / "pinhole.stl").string());
  EXPECT_TRUE(has_warning(r, "holes: 1 boundary loops"));
  EXPECT_THROW(load_mesh((d / "missing.stl").string()), Error);
  std::ofstream(d / "junk.stl") << "solid x\nthis is no stl\n";
  try {
    load_mesh((d / "junk.stl").string());
    FAIL() << "junk loaded";
  } catch (const Error& e) {
    EXPECT_TRUE(e.kind() == ErrorKind::kUnreadableFile ||
                e.kind() == ErrorKind::kNoSolid);
  }
}

TEST(MeshRead, NonManifoldEdgeIsAWarning) {
  const fs::path d = temp_dir();
  Soup c = cube(10);
  // A fin on the edge from (0,0,0) to (10,0,0): a third triangle there.
  c.points.push_back({5, -10, -10});
  c.triangles.push_back({0, 1, static_cast<int>(c.points.size()) - 1});
  write_ascii_stl(c, d / "fin.stl");
  const LoadResult r = load_mesh((d / "fin.stl").string());
  EXPECT_TRUE(has_warning(r, "non-manifold: 1 edges")) << r.warnings.size();
}

TEST(MeshExport, FacePropertiesRoundTripThroughOm) {
  const fs::path d = temp_dir();
  write(cube(10), d / "c.stl");
  const PartData p = load_mesh((d / "c.stl").string()).solids.at(0);
  std::vector<int> doubled;
  for (FaceId f : p.mesh.triangle_face) doubled.push_back(2 * f);
  write_tagged_mesh((d / "t.om").string(), p.mesh, {{"twice", doubled}});
  write_tagged_mesh((d / "t.ply").string(), p.mesh, {{"twice", doubled}});
  EXPECT_THROW(write_tagged_mesh((d / "t.obj").string(), p.mesh, {}), Error);
  // A wrong extension is a bad parameter; a file that cannot be written is a
  // failed write (exit 10, README "Exit codes"), not a bad option.
  const auto kind_of = [&](const std::string& path) {
    try {
      write_tagged_mesh(path, p.mesh, {});
    } catch (const Error& e) {
      return e.kind();
    }
    return ErrorKind::kInternal;
  };
  EXPECT_EQ(kind_of((d / "t.obj").string()), ErrorKind::kBadParameter);
  EXPECT_EQ(kind_of((d / "missing" / "t.ply").string()),
            ErrorKind::kWriteFailed);
  Mesh back;
  OpenMesh::FPropHandleT<int> id, twice;
  back.add_property(id, "face_id");
  back.add_property(twice, "twice");
  ASSERT_TRUE(OpenMesh::IO::read_mesh(back, (d / "t.om").string()));
  ASSERT_EQ(back.n_faces(), p.mesh.triangle_count());
  for (auto f : back.faces()) {
    EXPECT_EQ(back.property(id, f), p.mesh.triangle_face[f.idx()]);
    EXPECT_EQ(back.property(twice, f), doubled[f.idx()]);
  }
  std::ifstream ply(d / "t.ply", std::ios::binary);
  std::string header((std::istreambuf_iterator<char>(ply)), {});
  header = header.substr(0, header.find("end_header"));
  EXPECT_NE(header.find("face_id"), std::string::npos) << header;
  EXPECT_NE(header.find("twice"), std::string::npos) << header;
}

}  // namespace
}  // namespace demold
