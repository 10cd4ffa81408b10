// The CPU renderer on a procedural labelled part: a base block with a boss
// on top, each face coloured by a class; pixels of each class must appear
// where the faces of that class project, and the image is deterministic.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "box_mesh.hpp"
#include "demold/render.hpp"

namespace demold {
namespace {

using testing::add_box;

const Rgb kCavity{235, 150, 55}, kCore{65, 125, 215}, kSides{110, 185, 95},
    kBoss{215, 45, 50}, kWhite{255, 255, 255};

// Base block 40 x 20 x 10 (faces 1..6) with a boss 10 x 10 x 10 on its top
// (faces 7..12). Base top: cavity, base bottom: core, base sides: green,
// boss: red.
struct Labelled {
  TaggedMesh mesh;
  RenderInput input;
  Labelled() {
    add_box(mesh, {0, 0, 0}, {40, 20, 10}, 1);
    add_box(mesh, {10, 5, 10}, {20, 15, 20}, 7);
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const FaceId f = mesh.triangle_face[t];
      input.triangle_colour.push_back(f == 6   ? kCavity
                                      : f == 5 ? kCore
                                      : f <= 6 ? kSides
                                               : kBoss);
    }
    input.mesh = &mesh;
  }
};

RenderParams three_views(int w = 960, int h = 320) {
  RenderParams p;
  p.width = w;
  p.height = h;
  const Vec3 d{0, 0, 1};
  for (const char* v : {"iso", "+d", "-d"}) p.views.push_back(named_view(v, d));
  return p;
}

// Which of the palette colours `c` is a shade of (by chromaticity), or the
// background.
int classify(Rgb c, const std::vector<Rgb>& palette) {
  if (c.r > 250 && c.g > 250 && c.b > 250) return -1;
  const double s = c.r + c.g + c.b + 1e-9;
  int best = -2;
  double best_d = 0.02;
  for (size_t i = 0; i < palette.size(); ++i) {
    const Rgb& p = palette[i];
    const double ps = p.r + p.g + p.b;
    const double d = std::abs(c.r / s - p.r / ps) +
                     std::abs(c.g / s - p.g / ps) +
                     std::abs(c.b / s - p.b / ps);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int class_at(const Image& im, const PanelCamera& cam, const Vec3& p) {
  double x, y;
  cam.project(p, x, y);
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  EXPECT_GE(ix, cam.x0);
  EXPECT_LT(ix, cam.x0 + cam.width);
  EXPECT_GE(iy, cam.y0);
  EXPECT_LT(iy, cam.y0 + cam.height);
  return classify(im.at(ix, iy), {kCavity, kCore, kSides, kBoss});
}

TEST(Render, ViewsFollowTheParrtingDirection) {
  const Vec3 d{0, 0, 1};
  EXPECT_NEAR(dot(named_view("+d", d).look, d), -1, 1e-12);
  EXPECT_NEAR(dot(named_view("-d", d).look, d), 1, 1e-12);
  EXPECT_LT(dot(named_view("iso", d).look, d), -0.3);
  EXPECT_THROW(named_view("top", d), std::invalid_argument);
}

TEST(Render, ClassColoursAppearWhereTheirFacesProject) {
  Labelled part;
  const RenderParams params = three_views();
  const Image im = render(part.input, params);
  ASSERT_EQ(im.width, 960);
  ASSERT_EQ(im.height, 320);
  const std::vector<PanelCamera> cams = panel_cameras(part.input, params);
  ASSERT_EQ(cams.size(), 3u);
  const PanelCamera &iso = cams[0], &top = cams[1], &bottom = cams[2];
  enum { kCav = 0, kCor = 1, kSid = 2, kBos = 3, kBg = -1 };
  // From +d: the base's top (cavity) around the boss, the boss's top.
  EXPECT_EQ(class_at(im, top, {5, 10, 10}), kCav);
  EXPECT_EQ(class_at(im, top, {32, 4, 10}), kCav);
  EXPECT_EQ(class_at(im, top, {15, 10, 20}), kBos);
  EXPECT_EQ(class_at(im, top, {15, 13, 20}), kBos);
  // From -d: the bottom (core) everywhere inside the outline.
  EXPECT_EQ(class_at(im, bottom, {5, 10, 0}), kCor);
  EXPECT_EQ(class_at(im, bottom, {35, 3, 0}), kCor);
  EXPECT_EQ(class_at(im, bottom, {15, 10, 0}), kCor);
  // Iso (from +x, -y, +z): the -y side and +x side of the base, the top,
  // the boss's -y side.
  EXPECT_EQ(class_at(im, iso, {30, 0, 5}), kSid);
  EXPECT_EQ(class_at(im, iso, {40, 10, 5}), kSid);
  EXPECT_EQ(class_at(im, iso, {35, 15, 10}), kCav);
  EXPECT_EQ(class_at(im, iso, {15, 5, 15}), kBos);
  // Outside the part: background, in every panel.
  for (const PanelCamera& c : cams) {
    double x, y;
    c.project({-8, -8, -8}, x, y);
    if (x >= c.x0 && y >= 0) {
      EXPECT_EQ(classify(im.at(static_cast<int>(x), static_cast<int>(y)), {}),
                kBg);
    }
    EXPECT_EQ(classify(im.at(c.x0 + 3, c.height - 3), {}), kBg);
  }
}

TEST(Render, FaceEdgesAreDark) {
  Labelled part;
  const RenderParams params = three_views();
  const Image im = render(part.input, params);
  const PanelCamera top = panel_cameras(part.input, params)[1];
  // Across the boss's outline seen from +d (x = 10), some pixel is dark.
  double x, y;
  top.project({10, 10, 15}, x, y);
  int darkest = 255;
  for (int dx = -2; dx <= 2; ++dx) {
    const Rgb c = im.at(static_cast<int>(x) + dx, static_cast<int>(y));
    darkest = std::min<int>(darkest, std::max({c.r, c.g, c.b}));
  }
  EXPECT_LT(darkest, 130);
}

TEST(Render, HatchedTrianglesShowStripes) {
  Labelled part;
  part.input.triangle_hatched.assign(part.mesh.triangle_count(), 0);
  for (size_t t = 0; t < part.mesh.triangle_count(); ++t)
    part.input.triangle_hatched[t] = part.mesh.triangle_face[t] == 6;
  const RenderParams params = three_views();
  const Image im = render(part.input, params);
  const PanelCamera top = panel_cameras(part.input, params)[1];
  double x, y;
  top.project({32, 10, 10}, x, y);
  int lo = 255, hi = 0;
  for (int dy = -6; dy <= 6; ++dy)
    for (int dx = -6; dx <= 6; ++dx) {
      const Rgb c = im.at(static_cast<int>(x) + dx, static_cast<int>(y) + dy);
      EXPECT_EQ(classify(c, {kCavity}), 0);  // still the cavity's hue
      lo = std::min<int>(lo, c.r);
      hi = std::max<int>(hi, c.r);
    }
  EXPECT_GT(hi - lo, 60);  // dark and light stripes
  // Without the hatch, the top is evenly lit.
  const Image plain = render(Labelled().input, params);
  lo = 255, hi = 0;
  for (int dy = -6; dy <= 6; ++dy)
    for (int dx = -6; dx <= 6; ++dx) {
      const Rgb c =
          plain.at(static_cast<int>(x) + dx, static_cast<int>(y) + dy);
      lo = std::min<int>(lo, c.r);
      hi = std::max<int>(hi, c.r);
    }
  EXPECT_LT(hi - lo, 5);
}

TEST(Render, IsDeterministic) {
  Labelled part;
  Arrow a;
  a.from = {15, 10, 20};
  a.direction = {0, 0, 1};
  a.length = 15;
  a.label = "d";
  part.input.arrows.push_back(a);
  part.input.legend = {{kCavity, "cavity", false}, {kBoss, "blocked", true}};
  part.input.title = "labelled part";
  const RenderParams params = three_views(720, 300);
  const Image a1 = render(part.input, params);
  const Image a2 = render(part.input, params);
  EXPECT_EQ(a1.rgb, a2.rgb);
  const std::vector<uint8_t> png1 = encode_png(a1), png2 = encode_png(a2);
  ASSERT_GT(png1.size(), 100u);
  EXPECT_EQ(png1, png2);
  EXPECT_EQ(std::vector<uint8_t>(png1.begin(), png1.begin() + 4),
            (std::vector<uint8_t>{0x89, 'P', 'N', 'G'}));
  EXPECT_GT(legend_height(part.input, params), 0);
  if (const char* dir = std::getenv("DEMOLD_RENDER_OUT"))
    write_png(a1, std::string(dir) + "/labelled.png");
}

TEST(Render, RejectsBadInput) {
  Labelled part;
  RenderParams p = three_views();
  part.input.triangle_colour.pop_back();
  EXPECT_THROW(render(part.input, p), std::invalid_argument);
  Labelled ok;
  p.views.clear();
  EXPECT_THROW(render(ok.input, p), std::invalid_argument);
}

}  // namespace
}  // namespace demold

namespace demold {
namespace {

// A crowded picture: twelve arrows from one corner of the boss and twelve
// markers at one point (side cores of one pocket, say), the d marker along
// the ±d views, and a side list. Labels inside their panel, none on
// another, none left out; the d circle in the corner, off the part; the
// list at the right of the views.
TEST(Render, CrowdedLabelsDoNotOverlapAndStayInTheirPanel) {
  Labelled part;
  Arrow d;
  d.from = {15, 10, 20};
  d.direction = {0, 0, 1};
  d.length = 15;
  d.label = "d";
  d.corner_when_along_view = true;
  part.input.arrows.push_back(d);
  for (int k = 1; k <= 12; ++k) {
    Arrow a;
    a.from = {20, 15, 20};
    a.direction = normalized(Vec3{1, 0.1 * k, 0});
    a.length = 12;
    a.label = "F" + std::to_string(k);
    part.input.arrows.push_back(a);
    part.input.markers.push_back({{0, 0, 0}, std::to_string(12 + k), kBoss});
  }
  for (int k = 0; k < 30; ++k)
    part.input.side_list.push_back("side core " + std::to_string(k));
  part.input.legend = {{kCavity, "cavity", false}};
  const RenderParams params = three_views(960, 360);
  std::vector<PlacedLabel> placed;
  const Image im = render(part.input, params, &placed);
  const std::vector<PanelCamera> cams = panel_cameras(part.input, params);
  const int list_w = side_list_width(part.input, params);
  EXPECT_GT(list_w, 0);
  EXPECT_EQ(cams.back().x0 + cams.back().width, params.width - list_w);
  int in_views = 0, in_list = 0;
  for (size_t i = 0; i < placed.size(); ++i) {
    const PlacedLabel& a = placed[i];
    ASSERT_NE(a.panel, -2) << a.text << " left out";
    if (a.panel == -1) {
      ++in_list;
      EXPECT_GE(a.x0, params.width - list_w) << a.text;
      EXPECT_LE(a.x1, params.width) << a.text;
      continue;
    }
    ++in_views;
    const PanelCamera& c = cams.at(a.panel);
    EXPECT_GE(a.x0, c.x0) << a.text;
    EXPECT_LE(a.x1, c.x0 + c.width) << a.text;
    EXPECT_GE(a.y0, c.y0) << a.text;
    EXPECT_LE(a.y1, c.y0 + c.height) << a.text;
    for (size_t j = 0; j < i; ++j) {
      const PlacedLabel& b = placed[j];
      if (b.panel != a.panel) continue;
      const bool apart =
          a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0;
      EXPECT_TRUE(apart) << a.text << " on " << b.text << " in panel "
                         << a.panel;
    }
  }
  EXPECT_EQ(in_views, 3 * 25);
  EXPECT_EQ(in_list, 30);
  // In the ±d views the d circle sits in the top-right corner, so its label
  // is there too, beyond the part's projection.
  for (int panel : {1, 2}) {
    const PanelCamera& c = cams[panel];
    double right, top;
    c.project({40, 20, 20}, right, top);
    for (const PlacedLabel& a : placed)
      if (a.panel == panel && a.text == "d") {
        EXPECT_GT(a.x0, c.x0 + c.width / 2) << panel;
        EXPECT_LT(a.y1, c.y0 + c.height / 4) << panel;
      }
  }
  if (const char* dir = std::getenv("DEMOLD_RENDER_OUT"))
    write_png(im, std::string(dir) + "/crowded.png");
}

}  // namespace
}  // namespace demold
