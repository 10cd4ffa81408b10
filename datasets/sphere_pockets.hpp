// A large mesh for the mesh benchmark (scripts/bench-mesh.sh): a UV sphere
// with six rectangular pockets (two open towards +z, four undercuts along z
// around the equator), written straight to binary STL. No OCCT.
#pragma once

#include <array>
#include <string>

namespace demold::datasets {

/// Writes the sphere (radius mm, pockets `depth` mm deep) with at least
/// about `triangles` triangles; returns how many it has. Throws
/// std::runtime_error when the file cannot be written.
size_t write_sphere_with_pockets(const std::string& path, long triangles,
                                 double radius = 50.0, double depth = 5.0);

}  // namespace demold::datasets
