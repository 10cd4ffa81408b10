// demold-datasets OUTDIR: writes every labelled part as OUTDIR/NAME.step,
// its expectations as OUTDIR/NAME.expected.json, and OUTDIR/catalogue.tsv
// (file, direction "x,y,z", name; one header line). One line per part on
// stderr. Exit 0 on success, 1 on any failure, 2 on bad usage.
//
// demold-datasets OUTDIR --formats step,brep,iges: also NAME.brep and
// NAME.igs (not in the catalogue), for tests of the other readers.
// demold-datasets OUTDIR --stl REL: also NAME.stl, tessellated at the linear
// deflection REL of the part's diagonal (binary STL, OCCT's StlAPI).
// demold-datasets --stl-part NAME OUT.stl TRIANGLES: one labelled or feature
// part as an STL of at least TRIANGLES triangles (the deflection halved until
// it has them).
// demold-datasets --sphere-pockets OUT.stl TRIANGLES: the mesh benchmark's
// sphere with pockets (sphere_pockets.hpp).

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "dataset_io.hpp"
#include "feature_parts.hpp"
#include "labelled_parts.hpp"
#include "sphere_pockets.hpp"

namespace fs = std::filesystem;
namespace ds = demold::datasets;

namespace {

TopoDS_Shape part_shape(const std::string& name) {
  for (const std::string& n : ds::labelled_part_names())
    if (n == name) return ds::build_labelled_part(name).shape;
  return ds::build_feature_part(name).shape;
}

int stl_part(const std::string& name, const std::string& out, long wanted) {
  const TopoDS_Shape shape = part_shape(name);
  double deflection = 1e-3;
  for (int i = 0; i < 40; ++i, deflection /= 2) {
    const size_t n = ds::write_stl(shape, out, deflection, 5.0);
    if (static_cast<long>(n) >= wanted) {
      std::cerr << "demold-datasets: " << name << ": " << n
                << " triangles at deflection " << deflection << " -> " << out
                << '\n';
      return 0;
    }
  }
  std::cerr << "demold-datasets: error: " << name << " never reached " << wanted
            << " triangles\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--sphere-pockets") {
    const size_t n = ds::write_sphere_with_pockets(argv[2], std::atol(argv[3]));
    std::cerr << "demold-datasets: sphere with pockets: " << n
              << " triangles -> " << argv[2] << '\n';
    return 0;
  }
  const bool stl_one = argc == 5 && std::string(argv[1]) == "--stl-part";
  const bool with_stl = argc == 4 && std::string(argv[2]) == "--stl";
  const bool formats_given = argc == 4 && std::string(argv[2]) == "--formats";
  if (!(argc == 2 || with_stl || stl_one || formats_given) ||
      std::string(argv[1]) == "--help") {
    std::cerr << "usage: demold-datasets OUTDIR [--stl REL_DEFLECTION | "
                 "--formats step,brep,iges]\n"
                 "       demold-datasets --stl-part NAME OUT.stl TRIANGLES\n"
                 "       demold-datasets --sphere-pockets OUT.stl TRIANGLES\n";
    return 2;
  }
  const std::string formats = formats_given ? argv[3] : "step";
  const bool brep = formats.find("brep") != std::string::npos;
  const bool iges = formats.find("iges") != std::string::npos;
  try {
    ds::silence_occt_messages();
    if (stl_one) return stl_part(argv[2], argv[3], std::atol(argv[4]));
    const fs::path out = argv[1];
    fs::create_directories(out);
    ds::silence_occt_messages();
    std::ofstream catalogue(out / "catalogue.tsv");
    catalogue << "file\tdirection\tname\n";
    for (const std::string& name : ds::labelled_part_names()) {
      // Build one part at a time: a builder failure names its part.
      const ds::LabelledPart part = ds::build_labelled_part(name);
      const std::string step = part.name + ".step";
      ds::write_step(part.shape, (out / step).string());
      if (brep)
        ds::write_brep(part.shape, (out / (part.name + ".brep")).string());
      if (iges)
        ds::write_iges(part.shape, (out / (part.name + ".igs")).string());
      if (with_stl)
        ds::write_stl(part.shape, (out / (part.name + ".stl")).string(),
                      std::atof(argv[3]));
      std::ofstream json(out / (part.name + ".expected.json"));
      json << ds::expected_json(part);
      if (!json) throw std::runtime_error("cannot write the JSON of " + name);
      catalogue << step << '\t' << ds::format_direction(part.direction) << '\t'
                << part.name << '\n';
      std::cerr << "demold-datasets: " << part.name << ": " << part.faces.size()
                << " labelled faces, d = "
                << ds::format_direction(part.direction) << '\n';
    }
    if (!catalogue.flush())
      throw std::runtime_error("cannot write catalogue.tsv");
  } catch (const std::exception& e) {
    std::cerr << "demold-datasets: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
