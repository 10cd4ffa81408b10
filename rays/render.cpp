// CPU renderer: Embree primary rays (through RayScene) on an orthographic
// camera per view, supersampled, shaded with a head light, face edges found
// in image space where the face id changes, then arrows, labels and legend
// drawn in 2D with stb_easy_font. PNG through stb_image_write.
#include "demold/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "demold/rays.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace demold {

Image::Image(int w, int h, Rgb fill) : width(w), height(h) {
  rgb.resize(3 * static_cast<size_t>(w) * h);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

namespace {

// A unit vector perpendicular to d, from the world axis least aligned with
// it (ties go to x, then y): the same d always gives the same frame.
Vec3 perpendicular_axis(const Vec3& d) {
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(dot(axes[i], d)) < std::abs(dot(axes[best], d)) - 1e-12)
      best = i;
  return normalized(axes[best] - d * dot(axes[best], d));
}

int font_scale(const RenderParams& p) {
  return std::max(1, static_cast<int>(std::lround(
                         std::min(p.width / 3.0, 1.0 * p.height) / 270.0)));
}

// --- 2D drawing on the final image --------------------------------------

void blend(Image& im, int x, int y, Rgb c, double a) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  const Rgb o = im.at(x, y);
  auto mix = [a](uint8_t p, uint8_t q) {
    return static_cast<uint8_t>(std::lround(p * (1 - a) + q * a));
  };
  im.set(x, y, {mix(o.r, c.r), mix(o.g, c.g), mix(o.b, c.b)});
}

void fill_rect(Image& im, int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x)
      im.set(x, y, c);
}

int text_width(const std::string& s, int scale) {
  std::string copy = s;
  return stb_easy_font_width(copy.data()) * scale;
}

void draw_text_raw(Image& im, int x, int y, const std::string& s, int scale,
                   Rgb c) {
  if (s.empty()) return;
  std::string copy = s;
  std::vector<char> buffer(300 * (s.size() + 1));
  const int quads =
      stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(),
                          static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    float v[4][4];
    std::memcpy(v, buffer.data() + q * 64, 64);
    float lx = v[0][0], hx = v[0][0], ly = v[0][1], hy = v[0][1];
    for (int k = 1; k < 4; ++k) {
      lx = std::min(lx, v[k][0]);
      hx = std::max(hx, v[k][0]);
      ly = std::min(ly, v[k][1]);
      hy = std::max(hy, v[k][1]);
    }
    fill_rect(
        im, x + static_cast<int>(lx * scale), y + static_cast<int>(ly * scale),
        x + static_cast<int>(hx * scale), y + static_cast<int>(hy * scale), c);
  }
}

// Text with a white halo so that it reads over the shaded part.
void draw_text(Image& im, int x, int y, const std::string& s, int scale, Rgb c,
               bool halo = true) {
  if (halo)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx || dy)
          draw_text_raw(im, x + dx, y + dy, s, scale, {255, 255, 255});
  draw_text_raw(im, x, y, s, scale, c);
}

double segment_distance(double px, double py, double ax, double ay, double bx,
                        double by) {
  const double vx = bx - ax, vy = by - ay;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0 ? ((px - ax) * vx + (py - ay) * vy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = px - (ax + t * vx), dy = py - (ay + t * vy);
  return std::sqrt(dx * dx + dy * dy);
}

void draw_line(Image& im, double ax, double ay, double bx, double by,
               double width, Rgb c) {
  const double r = width / 2;
  const int x0 = static_cast<int>(std::floor(std::min(ax, bx) - r - 1));
  const int x1 = static_cast<int>(std::ceil(std::max(ax, bx) + r + 1));
  const int y0 = static_cast<int>(std::floor(std::min(ay, by) - r - 1));
  const int y1 = static_cast<int>(std::ceil(std::max(ay, by) + r + 1));
  for (int y = std::max(0, y0); y <= std::min(im.height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(im.width - 1, x1); ++x) {
      const double dist = segment_distance(x + 0.5, y + 0.5, ax, ay, bx, by);
      const double a = std::clamp(r + 0.5 - dist, 0.0, 1.0);
      if (a > 0) blend(im, x, y, c, a);
    }
}

void fill_triangle(Image& im, double ax, double ay, double bx, double by,
                   double cx, double cy, Rgb c) {
  const int x0 = static_cast<int>(std::floor(std::min({ax, bx, cx})));
  const int x1 = static_cast<int>(std::ceil(std::max({ax, bx, cx})));
  const int y0 = static_cast<int>(std::floor(std::min({ay, by, cy})));
  const int y1 = static_cast<int>(std::ceil(std::max({ay, by, cy})));
  auto edge = [](double px, double py, double qx, double qy, double x,
                 double y) {
    return (qx - px) * (y - py) - (qy - py) * (x - px);
  };
  const double area = edge(ax, ay, bx, by, cx, cy);
  if (std::abs(area) < 1e-9) return;
  for (int y = std::max(0, y0); y <= std::min(im.height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(im.width - 1, x1); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double w0 = edge(bx, by, cx, cy, px, py) / area;
      const double w1 = edge(cx, cy, ax, ay, px, py) / area;
      const double w2 = edge(ax, ay, bx, by, px, py) / area;
      if (w0 >= 0 && w1 >= 0 && w2 >= 0) im.set(x, y, c);
    }
}

void draw_circle(Image& im, double cx, double cy, double radius, double width,
                 Rgb c) {
  const int r = static_cast<int>(std::ceil(radius + width));
  for (int y = static_cast<int>(cy) - r; y <= static_cast<int>(cy) + r; ++y)
    for (int x = static_cast<int>(cx) - r; x <= static_cast<int>(cx) + r; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const double a =
          std::clamp(width / 2 + 0.5 - std::abs(d - radius), 0.0, 1.0);
      if (a > 0) blend(im, x, y, c, a);
    }
}

// Where a label goes: near `x, y`, preferably towards `ux, uy`.
struct LabelSpot {
  double x = 0, y = 0, ux = 1, uy = 0;
};

// The arrow's shape (or its circle when it lies along the view); returns
// where its label should go.
LabelSpot draw_arrow(Image& im, const PanelCamera& cam, const Arrow& a,
                     int scale) {
  double ax, ay, bx, by;
  cam.project(a.from, ax, ay);
  cam.project(a.from + a.direction * a.length, bx, by);
  const double len = std::hypot(bx - ax, by - ay);
  const double w = a.thickness * scale * 0.75 + 0.5;
  const double head = 5.0 * w + 4;
  if (len < std::max(8.0, 1.2 * head)) {
    // Along the view: a circle, with a dot towards the viewer, a cross away.
    const double r = 4.0 * w + 3;
    if (a.corner_when_along_view) {
      ax = cam.x0 + cam.width - r - 10 * scale - text_width(a.label, scale);
      ay = cam.y0 + r + 6 * scale;
    }
    draw_circle(im, ax, ay, r + 1, w + 2, {255, 255, 255});
    draw_circle(im, ax, ay, r, w, a.colour);
    if (dot(a.direction, cam.look) < 0) {
      draw_circle(im, ax, ay, w * 0.75, w * 1.5, a.colour);
    } else {
      const double k = r * 0.7;
      draw_line(im, ax - k, ay - k, ax + k, ay + k, w, a.colour);
      draw_line(im, ax - k, ay + k, ax + k, ay - k, w, a.colour);
    }
    return {ax + r, ay, 1, 0};
  }
  const double ux = (bx - ax) / len, uy = (by - ay) / len;
  const double sx = bx - ux * head, sy = by - uy * head;
  draw_line(im, ax, ay, sx, sy, w + 2, {255, 255, 255});
  draw_line(im, ax, ay, sx, sy, w, a.colour);
  const double hw = head * 0.45;
  fill_triangle(im, bx, by, sx - uy * hw, sy + ux * hw, sx + uy * hw,
                sy - ux * hw, a.colour);
  return {bx, by, ux, uy};
}

// A marker: a ring with a white halo and a dot.
LabelSpot draw_marker(Image& im, const PanelCamera& cam, const Marker& m,
                      int scale) {
  double x, y;
  cam.project(m.at, x, y);
  const double r = 3.0 * scale + 2;
  draw_circle(im, x, y, r, 2.0 * scale + 3, {255, 255, 255});
  draw_circle(im, x, y, r, 1.5 * scale + 0.5, m.colour);
  draw_circle(im, x, y, 0.5, 1.5 * scale, m.colour);
  return {x + r, y - r, 0.7071, -0.7071};
}

// Places labels in one panel: each at the nearest spot around its point,
// first towards its preferred side, that lies inside the panel and meets
// no label placed before (nor the panel's name).
class LabelPlacer {
 public:
  LabelPlacer(const PanelCamera& cam, int scale, int panel)
      : cam_(cam), s_(scale), panel_(panel) {}
  void occupy(int x0, int y0, int x1, int y1) {
    boxes_.push_back({"", x0, y0, x1, y1, panel_});
  }
  PlacedLabel place(Image& im, const std::string& text, const LabelSpot& at,
                    Rgb colour) {
    const int w = text_width(text, s_) + 2, h = 8 * s_ + 2;
    const double base = std::atan2(at.uy, at.ux);
    for (int ring = 0; ring < 10; ++ring) {
      const double radius = 3 * s_ + ring * (h + 1);
      for (int k = 0; k < 16; ++k) {
        // base, base + 1/16 turn, base - 1/16 turn, ...
        const int step = (k + 1) / 2 * (k % 2 ? 1 : -1);
        const double t = base + step * (2 * M_PI / 16);
        const double ux = std::cos(t), uy = std::sin(t);
        const double cx =
            at.x + ux * (radius + 0.5 * (std::abs(ux) * w + std::abs(uy) * h));
        const double cy =
            at.y + uy * (radius + 0.5 * (std::abs(ux) * w + std::abs(uy) * h));
        PlacedLabel b{text,
                      static_cast<int>(std::lround(cx - w / 2.0)),
                      static_cast<int>(std::lround(cy - h / 2.0)),
                      0,
                      0,
                      panel_};
        b.x0 = std::clamp(b.x0, cam_.x0 + 2, cam_.x0 + cam_.width - w - 2);
        b.y0 = std::clamp(b.y0, cam_.y0 + 2, cam_.y0 + cam_.height - h - 2);
        b.x1 = b.x0 + w;
        b.y1 = b.y0 + h;
        if (b.x0 < cam_.x0 || b.y0 < cam_.y0 || collides(b)) continue;
        boxes_.push_back(b);
        // A leader line to a label set away from its point.
        const double nx = std::clamp(at.x, 1.0 * b.x0, 1.0 * b.x1);
        const double ny = std::clamp(at.y, 1.0 * b.y0, 1.0 * b.y1);
        if (std::hypot(nx - at.x, ny - at.y) > 6 * s_)
          draw_line(im, at.x, at.y, nx, ny, 1.0, colour);
        draw_text(im, b.x0 + 1, b.y0 + 1, text, s_, colour);
        return b;
      }
    }
    return {text, 0, 0, 0, 0, -2};  // no room: left out
  }

 private:
  bool collides(const PlacedLabel& b) const {
    for (const PlacedLabel& o : boxes_)
      if (b.x0 < o.x1 + 1 && o.x0 < b.x1 + 1 && b.y0 < o.y1 + 1 &&
          o.y0 < b.y1 + 1)
        return true;
    return false;
  }
  const PanelCamera& cam_;
  int s_, panel_;
  std::vector<PlacedLabel> boxes_;
};

// The arrows, markers and their labels, and the name of panel `i`.
void draw_overlays(Image& im, const PanelCamera& c, const RenderInput& input,
                   int s, int i, std::vector<PlacedLabel>* placed) {
  std::vector<LabelSpot> arrow_spots, marker_spots;
  for (const Marker& m : input.markers)
    marker_spots.push_back(draw_marker(im, c, m, s));
  for (const Arrow& a : input.arrows)
    arrow_spots.push_back(draw_arrow(im, c, a, s));
  draw_text(im, c.x0 + 6 * s, c.y0 + 4 * s, c.view.name, s + 1, {30, 30, 30});
  LabelPlacer labels(c, s, i);
  labels.occupy(c.x0, c.y0, c.x0 + 10 * s + text_width(c.view.name, s + 1),
                c.y0 + 16 * s);
  std::vector<PlacedLabel> out;
  for (size_t k = 0; k < input.arrows.size(); ++k)
    out.push_back(labels.place(im, input.arrows[k].label, arrow_spots[k],
                               input.arrows[k].colour));
  for (size_t k = 0; k < input.markers.size(); ++k)
    out.push_back(labels.place(im, input.markers[k].label, marker_spots[k],
                               input.markers[k].colour));
  if (placed) placed->insert(placed->end(), out.begin(), out.end());
}

// Rows of the side list per column, in a panel `ph` pixels high.
int side_list_rows(int ph, int s) {
  return std::max(1, (ph - 12 * s) / (11 * s));
}

// The side list's font scale and its width at that scale: the views' font
// when the list fits in a third of the image, else one size smaller.
int side_list_layout(const RenderInput& input, const RenderParams& params,
                     int& width) {
  width = 0;
  if (input.side_list.empty()) return 1;
  const int ph = std::max(8, params.height - legend_height(input, params));
  int s = font_scale(params);
  for (;; --s) {
    const int rows = side_list_rows(ph, s);
    int colw = 0;
    for (const std::string& l : input.side_list)
      colw = std::max(colw, text_width(l, s) + 10 * s);
    const int n = static_cast<int>(input.side_list.size());
    width = ((n + rows - 1) / rows) * colw + 6 * s;
    if (width <= params.width / 3 || s == 1) break;
  }
  width = std::min(width, params.width / 3);
  return s;
}

// The side list: columns of lines at the right of the views.
void draw_side_list(Image& im, const RenderInput& input,
                    const RenderParams& params, int ph,
                    std::vector<PlacedLabel>* placed) {
  int listw = 0;
  const int s = side_list_layout(input, params, listw);
  if (listw == 0) return;
  const int x0 = params.width - listw;
  fill_rect(im, x0, 0, params.width, ph, {250, 250, 250});
  fill_rect(im, x0, 0, x0 + 1, ph, {200, 200, 200});
  const int rows = side_list_rows(ph, s);
  int colw = 0;
  for (const std::string& l : input.side_list)
    colw = std::max(colw, text_width(l, s) + 10 * s);
  for (size_t k = 0; k < input.side_list.size(); ++k) {
    const int x = x0 + 6 * s + static_cast<int>(k / rows) * colw;
    const int y = 6 * s + static_cast<int>(k % rows) * 11 * s;
    if (x + colw > params.width + 10 * s) break;  // the list is cut short
    draw_text(im, x, y, input.side_list[k], s, {20, 20, 20}, false);
    if (placed)
      placed->push_back({input.side_list[k], x, y,
                         x + text_width(input.side_list[k], s), y + 8 * s, -1});
  }
}

}  // namespace

View named_view(const std::string& name, const Vec3& direction) {
  const Vec3 d = normalized(direction);
  const Vec3 r = perpendicular_axis(d);
  const Vec3 f = cross(d, r);
  View v;
  v.name = name;
  if (name == "+d") {
    v.look = -d;
    v.up = f;
  } else if (name == "-d") {
    v.look = d;
    v.up = f;
  } else if (name == "iso") {
    v.look = -normalized(r - f * 1.3 + d * 1.1);
    v.up = d;
  } else if (name == "iso-") {  // the same from below
    v.look = -normalized(r - f * 1.3 - d * 1.1);
    v.up = -d;
  } else {
    throw std::invalid_argument("unknown view '" + name +
                                "' (iso, iso-, +d, -d)");
  }
  return v;
}

void PanelCamera::project(const Vec3& p, double& px, double& py) const {
  const Vec3 q = p - centre;
  px = x0 + width / 2.0 + dot(q, right) * scale;
  py = y0 + height / 2.0 - dot(q, up) * scale;
}

int legend_height(const RenderInput& input, const RenderParams& params) {
  const int s = font_scale(params);
  const int line = 14 * s;
  int rows = input.title.empty() ? 0 : 1;
  if (!input.legend.empty()) {
    rows += 1;
    int x = 8;
    for (const LegendEntry& e : input.legend) {
      const int w = 16 * s + text_width(e.label, s) + 14 * s;
      if (x + w > params.width && x > 8) {
        ++rows;
        x = 8;
      }
      x += w;
    }
  }
  return rows ? rows * line + 8 : 0;
}

int side_list_width(const RenderInput& input, const RenderParams& params) {
  int width = 0;
  side_list_layout(input, params, width);
  return width;
}

std::vector<PanelCamera> panel_cameras(const RenderInput& input,
                                       const RenderParams& params) {
  if (!input.mesh) throw std::invalid_argument("render: no mesh");
  if (params.views.empty()) throw std::invalid_argument("render: no views");
  if (params.width < 16 || params.height < 16)
    throw std::invalid_argument("render: image smaller than 16x16");
  const int n = static_cast<int>(params.views.size());
  const int lh = legend_height(input, params);
  const int ph = std::max(8, params.height - lh);
  const int s = font_scale(params);
  const int views_w = params.width - side_list_width(input, params);
  std::vector<PanelCamera> cams;
  for (int i = 0; i < n; ++i) {
    PanelCamera c;
    c.view = params.views[i];
    c.look = normalized(c.view.look);
    c.up = normalized(c.view.up - c.look * dot(c.view.up, c.look));
    if (norm(c.up) < 0.5) c.up = perpendicular_axis(c.look);
    c.right = cross(c.look, c.up);
    c.x0 = views_w * i / n;
    c.width = views_w * (i + 1) / n - c.x0;
    c.y0 = 0;
    c.height = ph;
    double lo_r = 1e300, hi_r = -1e300, lo_u = 1e300, hi_u = -1e300,
           lo_l = 1e300;
    auto add = [&](const Vec3& p) {
      lo_r = std::min(lo_r, dot(p, c.right));
      hi_r = std::max(hi_r, dot(p, c.right));
      lo_u = std::min(lo_u, dot(p, c.up));
      hi_u = std::max(hi_u, dot(p, c.up));
      lo_l = std::min(lo_l, dot(p, c.look));
    };
    for (const Vec3& p : input.mesh->vertices) add(p);
    for (const Arrow& a : input.arrows) {
      add(a.from);
      add(a.from + a.direction * a.length);
    }
    if (lo_r > hi_r) lo_r = hi_r = lo_u = hi_u = lo_l = 0;
    const double margin = 0.05 * std::min(c.width, c.height) + 6 * s;
    const double top = 16.0 * s;  // the view's name
    const double ex = std::max(hi_r - lo_r, 1e-9);
    const double ey = std::max(hi_u - lo_u, 1e-9);
    c.scale = std::min((c.width - 2 * margin) / ex,
                       (c.height - 2 * margin - top) / ey);
    c.scale = std::max(c.scale, 1e-9);
    // Centre slightly below the middle, leaving room for the name.
    const double cu = 0.5 * (lo_u + hi_u) + 0.5 * top / c.scale;
    c.centre = c.right * (0.5 * (lo_r + hi_r)) + c.up * cu + c.look * lo_l;
    cams.push_back(c);
  }
  return cams;
}

Image render(const RenderInput& input, const RenderParams& params,
             std::vector<PlacedLabel>* placed) {
  const std::vector<PanelCamera> cams = panel_cameras(input, params);
  const TaggedMesh& mesh = *input.mesh;
  if (input.triangle_colour.size() != mesh.triangles.size())
    throw std::invalid_argument("render: one colour per triangle expected");
  if (!input.triangle_hatched.empty() &&
      input.triangle_hatched.size() != mesh.triangles.size())
    throw std::invalid_argument("render: one hatch flag per triangle expected");
  if (!input.triangle_probe.empty() &&
      input.triangle_probe.size() != mesh.triangles.size())
    throw std::invalid_argument("render: one probe code per triangle expected");
  const int ss = std::clamp(params.supersample, 1, 4);
  const int s = font_scale(params);
  Image im(params.width, params.height, params.background);

  // Smooth normals within a face: faces do not share vertices, so averaging
  // the area-weighted normals of a vertex's triangles never crosses an edge.
  std::vector<Vec3> vn(mesh.vertices.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tr = mesh.triangles[t];
    const Vec3 n = cross(mesh.vertices[tr[1]] - mesh.vertices[tr[0]],
                         mesh.vertices[tr[2]] - mesh.vertices[tr[0]]);
    for (int k = 0; k < 3; ++k) vn[tr[k]] += n;
  }
  for (Vec3& n : vn) n = normalized(n);

  BBox box;
  for (const Vec3& p : mesh.vertices) box.add(p);
  const double diag = std::max(box.diagonal(), 1e-6);
  RayScene scene(mesh);

  for (const PanelCamera& c : cams) {
    const int sw = c.width * ss, sh = c.height * ss;
    std::vector<Ray> rays(static_cast<size_t>(sw) * sh);
    for (int y = 0; y < sh; ++y)
      for (int x = 0; x < sw; ++x) {
        const double px = c.x0 + (x + 0.5) / ss, py = c.y0 + (y + 0.5) / ss;
        Ray& r = rays[static_cast<size_t>(y) * sw + x];
        r.origin = c.centre +
                   c.right * ((px - c.x0 - c.width / 2.0) / c.scale) -
                   c.up * ((py - c.y0 - c.height / 2.0) / c.scale) -
                   c.look * (0.1 * diag);
        r.direction = c.look;
      }
    std::vector<RayHit> hits;
    scene.intersect(rays, hits);
    // Shadow probes from the visible points of probed triangles.
    std::vector<uint8_t> probe_blocked(hits.size(), 0);
    if (!input.triangle_probe.empty()) {
      std::vector<Ray> probes;
      std::vector<size_t> owner;
      for (size_t i = 0; i < hits.size(); ++i) {
        if (!hits[i].hit()) continue;
        const uint8_t code = input.triangle_probe[hits[i].triangle];
        if (!code) continue;
        const Vec3 p = rays[i].origin + rays[i].direction * hits[i].t;
        const Vec3 n = mesh.triangle_normal(hits[i].triangle);
        for (int bit = 1; bit <= 2; ++bit) {
          if (!(code & bit)) continue;
          Ray r;
          r.origin = p + n * input.probe_offset;
          r.direction = input.probe_direction * (bit == 1 ? 1.0 : -1.0);
          probes.push_back(r);
          owner.push_back(i);
        }
        probe_blocked[i] = 1;
      }
      std::vector<RayHit> probe_hits;
      scene.intersect(probes, probe_hits);
      for (size_t k = 0; k < probes.size(); ++k)
        if (!probe_hits[k].hit()) probe_blocked[owner[k]] = 0;
    }
    const Vec3 light = normalized(-c.look * 1.0 + c.up * 0.55 - c.right * 0.35);
    std::vector<int64_t> key(hits.size(), -1);
    std::vector<double> col(3 * hits.size());
    for (size_t i = 0; i < hits.size(); ++i) {
      const RayHit& h = hits[i];
      double* o = &col[3 * i];
      if (!h.hit()) {
        o[0] = params.background.r;
        o[1] = params.background.g;
        o[2] = params.background.b;
        continue;
      }
      key[i] = mesh.triangle_face[h.triangle];
      const auto& tr = mesh.triangles[h.triangle];
      Vec3 n = normalized(vn[tr[0]] * (1.0 - h.u - h.v) + vn[tr[1]] * h.u +
                          vn[tr[2]] * h.v);
      if (norm(n) < 0.5) n = mesh.triangle_normal(h.triangle);
      if (dot(n, c.look) > 0) n = -n;
      const double shade = 0.32 + 0.68 * std::max(0.0, dot(n, light));
      const Rgb base = probe_blocked[i] ? input.probe_blocked_colour
                                        : input.triangle_colour[h.triangle];
      double k = shade;
      if (probe_blocked[i] || (!input.triangle_hatched.empty() &&
                               input.triangle_hatched[h.triangle])) {
        const int x = static_cast<int>(i % sw), y = static_cast<int>(i / sw);
        const int period = 8 * ss;
        if (((x + y) % period + period) % period < period / 2) k *= 0.45;
      }
      o[0] = base.r * k;
      o[1] = base.g * k;
      o[2] = base.b * k;
    }
    // Edges: samples next to a sample of another face (or the background).
    const Rgb edge{35, 35, 35};
    if (params.edges)
      for (int y = 0; y < sh; ++y)
        for (int x = 0; x < sw; ++x) {
          const size_t i = static_cast<size_t>(y) * sw + x;
          bool boundary = false;
          const int nx[8] = {x - 1, x + 1, x, x, x - 1, x + 1, x - 1, x + 1};
          const int ny[8] = {y, y, y - 1, y + 1, y - 1, y - 1, y + 1, y + 1};
          for (int k = 0; k < 8 && !boundary; ++k) {
            if (nx[k] < 0 || ny[k] < 0 || nx[k] >= sw || ny[k] >= sh) continue;
            const size_t j = static_cast<size_t>(ny[k]) * sw + nx[k];
            boundary = key[j] != key[i] && (key[i] >= 0 || key[j] >= 0);
          }
          if (!boundary) continue;
          // Mark the part's side only, so that silhouettes stay crisp.
          if (key[i] < 0) continue;
          col[3 * i] = edge.r;
          col[3 * i + 1] = edge.g;
          col[3 * i + 2] = edge.b;
        }
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        double acc[3] = {0, 0, 0};
        for (int j = 0; j < ss; ++j)
          for (int i = 0; i < ss; ++i) {
            const size_t k = static_cast<size_t>(y * ss + j) * sw + x * ss + i;
            for (int ch = 0; ch < 3; ++ch) acc[ch] += col[3 * k + ch];
          }
        auto q = [&](double v) {
          return static_cast<uint8_t>(
              std::clamp(std::lround(v / (ss * ss)), 0L, 255L));
        };
        im.set(c.x0 + x, c.y0 + y, {q(acc[0]), q(acc[1]), q(acc[2])});
      }
    draw_overlays(im, c, input, s, static_cast<int>(&c - cams.data()), placed);
    if (c.x0 > 0)
      fill_rect(im, c.x0, c.y0, c.x0 + 1, c.y0 + c.height, {200, 200, 200});
  }

  // Legend strip: the title, then colour swatches with their labels.
  const int lh = legend_height(input, params);
  draw_side_list(im, input, params, params.height - lh, placed);
  if (lh > 0) {
    const int top = params.height - lh;
    fill_rect(im, 0, top, params.width, params.height, {245, 245, 245});
    fill_rect(im, 0, top, params.width, top + 1, {200, 200, 200});
    const int line = 14 * s;
    int y = top + 5;
    if (!input.title.empty()) {
      draw_text(im, 8, y + 2 * s, input.title, s, {20, 20, 20}, false);
      y += line;
    }
    int x = 8;
    for (const LegendEntry& e : input.legend) {
      const int w = 16 * s + text_width(e.label, s) + 14 * s;
      if (x + w > params.width && x > 8) {
        x = 8;
        y += line;
      }
      const int sw = 12 * s, sh = 10 * s;
      fill_rect(im, x - 1, y - 1, x + sw + 1, y + sh + 1, {60, 60, 60});
      fill_rect(im, x, y, x + sw, y + sh, e.colour);
      if (e.hatched)
        for (int yy = y; yy < y + sh; ++yy)
          for (int xx = x; xx < x + sw; ++xx)
            if (((xx + yy) % 8) < 4) {
              const Rgb o = im.at(xx, yy);
              im.set(xx, yy,
                     {static_cast<uint8_t>(o.r * 0.45),
                      static_cast<uint8_t>(o.g * 0.45),
                      static_cast<uint8_t>(o.b * 0.45)});
            }
      draw_text(im, x + sw + 4 * s, y + s, e.label, s, {20, 20, 20}, false);
      x += w;
    }
  }
  return im;
}

namespace {
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* p = static_cast<const uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}
}  // namespace

std::vector<uint8_t> encode_png(const Image& image) {
  std::vector<uint8_t> out;
  if (image.width <= 0 || image.height <= 0) return out;
  stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 3,
                         image.rgb.data(), image.width * 3);
  return out;
}

bool write_png(const Image& image, const std::string& path) {
  const std::vector<uint8_t> bytes = encode_png(image);
  if (bytes.empty()) return false;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok;
}

}  // namespace demold
