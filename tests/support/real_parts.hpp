// The real parts of ../shared/datasets/real that OCCT 7.6 reads as valid
// solids, by their MANIFEST.tsv (tests skip when it is absent).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace demold::testing {

struct RealPart {
  std::string file;  ///< relative to the real/ folder
  int solids = 0;
};

/// The manifest's parts with `valid=1` and at least one solid.
inline std::vector<RealPart> valid_real_parts(
    const std::filesystem::path& dir) {
  std::vector<RealPart> out;
  std::ifstream in(dir / "MANIFEST.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, '\t');) cols.push_back(c);
    if (cols.size() < 7) continue;
    const std::string& reading = cols[6];
    const auto at = reading.find("solids=");
    if (at == std::string::npos || reading.find("valid=1") == std::string::npos)
      continue;
    const int solids = std::stoi(reading.substr(at + 7));
    if (solids > 0) out.push_back({cols[0], solids});
  }
  return out;
}

}  // namespace demold::testing
