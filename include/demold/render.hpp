// CPU rendering of a tagged mesh with Embree primary rays (no GPU, no
// display): orthographic views side by side, per-triangle colours chosen by
// the caller, simple shading, face edges, arrows, a legend; PNG via stb.
// Plain types only; Embree stays in rays/.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "demold/part.hpp"

namespace demold {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const {
    return r == o.r && g == o.g && b == o.b;
  }
};

/// An 8-bit RGB image, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  ///< 3 * width * height

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});
  Rgb at(int x, int y) const {
    const size_t i = 3 * (static_cast<size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const size_t i = 3 * (static_cast<size_t>(y) * width + x);
    rgb[i] = c.r;
    rgb[i + 1] = c.g;
    rgb[i + 2] = c.b;
  }
};

/// An orthographic view: the camera looks along `look` (unit), `up` is the
/// screen's up (made orthogonal to `look`).
struct View {
  std::string name;  ///< drawn in the panel's corner ("iso", "+d", ...)
  Vec3 look;
  Vec3 up;
};

/// The three default views for a parting direction d: "iso" (from the +d
/// side, diagonally), "+d" (from +d looking along -d: what the cavity
/// sees) and "-d" (from -d looking along +d: what the core sees).
View named_view(const std::string& name, const Vec3& d);

/// An arrow in model space, drawn over the shaded part. An arrow almost
/// parallel to the view is drawn as a circle with a dot (towards the
/// viewer) or a cross (away).
struct Arrow {
  Vec3 from;
  Vec3 direction;     ///< unit
  double length = 0;  ///< mm
  Rgb colour;
  std::string label;
  int thickness = 2;  ///< pixels
  /// A direction rather than a place (demold: d): when it lies along the
  /// view, its circle goes to the panel's top-right corner, off the part.
  bool corner_when_along_view = false;
};

/// A numbered point of the part drawn as a ring with its label (demold: a
/// side core without a straight release, at its faces' centroid).
struct Marker {
  Vec3 at;
  std::string label;
  Rgb colour;
};

/// A label as render() placed it: its box in image pixels (x1, y1
/// exclusive) and its panel (-1: the side list). Labels of one panel never
/// overlap one another nor the panel's name, and lie inside their panel.
struct PlacedLabel {
  std::string text;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int panel = 0;
};

struct LegendEntry {
  Rgb colour;
  std::string label;
  bool hatched = false;  ///< drawn with the blocked-part stripes
};

/// What to draw. `triangle_colour` has one colour per mesh triangle;
/// `triangle_hatched` (empty or one per triangle) marks triangles drawn
/// with dark diagonal stripes (demold: the blocked part of a partially
/// accessible face).
struct RenderInput {
  const TaggedMesh* mesh = nullptr;
  std::vector<Rgb> triangle_colour;
  std::vector<uint8_t> triangle_hatched;
  /// Per-pixel shadow probes (empty or one per triangle): 0 for none, else
  /// bit 1 probes along +probe_direction, bit 2 along -probe_direction. A
  /// visible point of such a triangle whose every probe ray (from the point,
  /// probe_offset mm off the triangle along its normal) meets the mesh is
  /// drawn hatched in probe_blocked_colour (demold: the blocked part of a
  /// partially accessible face, decided per pixel).
  std::vector<uint8_t> triangle_probe;
  Vec3 probe_direction;
  double probe_offset = 0;
  Rgb probe_blocked_colour;
  std::vector<Arrow> arrows;
  std::vector<Marker> markers;
  /// Lines drawn in a column at the right of the views (demold: the
  /// numbered side cores when the views are crowded); empty: no column.
  std::vector<std::string> side_list;
  std::vector<LegendEntry> legend;
  std::string title;  ///< drawn above the legend; may be empty
};

struct RenderParams {
  int width = 1440, height = 540;  ///< the whole image
  std::vector<View> views;         ///< side by side; at least one
  /// Rays per pixel along each axis (2: 4 rays per pixel, averaged).
  int supersample = 2;
  bool edges = true;  ///< dark lines where the face id changes
  Rgb background{255, 255, 255};
};

/// Where one view's panel lies in the image and how it maps model space to
/// pixels (for overlays and for tests).
struct PanelCamera {
  View view;
  Vec3 right, up, look;  ///< unit screen axes
  Vec3 centre;           ///< model point at the panel centre
  double scale = 1;      ///< pixels per mm
  int x0 = 0, y0 = 0, width = 0, height = 0;  ///< panel in the image
  /// Pixel coordinates of model point `p` (may fall outside the panel).
  void project(const Vec3& p, double& px, double& py) const;
};

/// The cameras render() uses for `input` and `params`, one per view.
std::vector<PanelCamera> panel_cameras(const RenderInput& input,
                                       const RenderParams& params);

/// Height in pixels of the legend strip at the bottom of the image.
int legend_height(const RenderInput& input, const RenderParams& params);
/// Width in pixels of the side list's column (0 without a list): its
/// columns of lines, at most a third of the image.
int side_list_width(const RenderInput& input, const RenderParams& params);

/// Renders every view. Deterministic: the same input gives the same bytes.
/// Arrow and marker labels are placed around their point, the nearest free
/// spot inside the panel (a leader line when it is far); a label with no
/// free spot is left out and still listed in `placed` with panel -2.
/// Throws std::invalid_argument for a missing mesh, colours of the wrong
/// size, no views or a size below 16x16.
/// @param placed when not null, receives every label as placed
Image render(const RenderInput& input, const RenderParams& params,
             std::vector<PlacedLabel>* placed = nullptr);

/// PNG bytes of `image` (stb_image_write).
std::vector<uint8_t> encode_png(const Image& image);
/// Writes `image` as a PNG file; false when the file cannot be written.
bool write_png(const Image& image, const std::string& path);

}  // namespace demold
