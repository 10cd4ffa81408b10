// Parting directions from the command line.
#include <cmath>
#include <sstream>

#include "parse_direction.hpp"
#include "demold/error.hpp"

namespace demold {

Vec3 parse_direction(const std::string& text) {
  auto fail = [&](const std::string& why) -> Vec3 {
    throw Error(ErrorKind::kInvalidDirection,
                "invalid direction '" + text + "': " + why);
  };
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  if (s.empty()) return fail("empty");
  // Axis shorthand: [+|-]x|y|z.
  {
    std::string axis = s;
    double sign = 1;
    if (axis[0] == '+' || axis[0] == '-') {
      sign = axis[0] == '-' ? -1 : 1;
      axis = axis.substr(1);
    }
    if (axis.size() == 1) {
      const char a = static_cast<char>(std::tolower(axis[0]));
      if (a == 'x') return {sign, 0, 0};
      if (a == 'y') return {0, sign, 0};
      if (a == 'z') return {0, 0, sign};
    }
  }
  double v[3];
  std::stringstream in(s);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) return fail("expected three components x,y,z");
    size_t used = 0;
    try {
      v[n] = std::stod(part, &used);
    } catch (const std::exception&) {
      return fail("'" + part + "' is not a number");
    }
    if (used != part.size()) return fail("'" + part + "' is not a number");
    if (!std::isfinite(v[n])) return fail("components must be finite");
    ++n;
  }
  if (n != 3 || s.back() == ',')
    return fail("expected three components x,y,z or +x, -y, z");
  const Vec3 d{v[0], v[1], v[2]};
  const double len = norm(d);
  if (!(len > 1e-12)) return fail("zero vector");
  return d / len;
}

}  // namespace demold
