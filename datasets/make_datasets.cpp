// demold-datasets OUTDIR [--formats step,brep,iges]: writes every labelled part
// as OUTDIR/NAME.step, its expectations as OUTDIR/NAME.expected.json, and
// OUTDIR/catalogue.tsv (file, direction "x,y,z", name; one header line). One
// line per part on stderr. --formats also writes NAME.brep and NAME.igs (not in
// the catalogue), for tests of the other readers. Exit 0 on success, 1 on any
// failure, 2 on bad usage.

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "dataset_io.hpp"
#include "labelled_parts.hpp"

namespace fs = std::filesystem;
namespace ds = demold::datasets;

int main(int argc, char** argv) {
  const bool formats_given = argc == 4 && std::string(argv[2]) == "--formats";
  if ((argc != 2 && !formats_given) || std::string(argv[1]) == "--help") {
    std::cerr << "usage: demold-datasets OUTDIR [--formats step,brep,iges]\n";
    return 2;
  }
  const std::string formats = formats_given ? argv[3] : "step";
  const bool brep = formats.find("brep") != std::string::npos;
  const bool iges = formats.find("iges") != std::string::npos;
  try {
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
