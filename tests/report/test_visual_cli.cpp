// `demold render`, `analyze --png/--gltf` and `report --html` end to end on
// the parts datasets/ makes; the HTML report also in headless Chromium
// (Debian's chromium, from scripts/install-deps.sh): filters and 3D view.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int sh(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int demold(const std::string& args) {
  return sh(std::string(DEMOLD_EXE) + " " + args +
            " >/dev/null 2>&1 </dev/null");
}

// Width and height from a PNG's IHDR, or 0 x 0 when not a PNG.
std::pair<int, int> png_size(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  return {be(16), be(20)};
}

class VisualCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() /
           ("demold_visual_" + std::to_string(getpid()));
    fs::create_directories(dir_ / "parts");
    ASSERT_EQ(sh(std::string(DEMOLD_DATASETS_EXE) + " " +
                 (dir_ / "parts").string() + " >/dev/null 2>&1"),
              0);
  }
  static void TearDownTestSuite() {
    if (!std::getenv("DEMOLD_KEEP_TEST_OUTPUT")) fs::remove_all(dir_);
  }
  static std::string part(const std::string& name) {
    return (dir_ / "parts" / (name + ".step")).string();
  }
  static fs::path dir_;
};
fs::path VisualCli::dir_;

TEST_F(VisualCli, RenderWritesADeterministicPng) {
  const std::string a = (dir_ / "a.png").string(),
                    b = (dir_ / "b.png").string();
  ASSERT_EQ(demold("render " + part("box_blind_side_hole") + " -d +z --out " +
                   a + " --size 600x240"),
            0);
  ASSERT_EQ(demold("render " + part("box_blind_side_hole") + " -d +z --out " +
                   b + " --size 600x240"),
            0);
  const std::string bytes = slurp(a);
  EXPECT_EQ(png_size(bytes), std::make_pair(600, 240));
  EXPECT_EQ(bytes, slurp(b));
  EXPECT_EQ(demold("render " + part("box_blind_side_hole") + " -d +z --out " +
                   a + " --views iso,top"),
            2);
  // Coloured by draft class instead of element: the same size, other pixels.
  const std::string c = (dir_ / "c.png").string();
  ASSERT_EQ(demold("render " + part("box_blind_side_hole") + " -d +z --out " +
                   c + " --size 600x240 --views draft,iso,+d,-d"),
            0);
  const std::string draft_bytes = slurp(c);
  EXPECT_EQ(png_size(draft_bytes), std::make_pair(600, 240));
  EXPECT_NE(draft_bytes, bytes);
  EXPECT_EQ(demold("render " + part("box_blind_side_hole") + " -d +z --out " +
                   a + " --size 12"),
            2);
  EXPECT_EQ(demold("render " + part("box_blind_side_hole") + " -d +z"), 2);
  EXPECT_EQ(
      demold("render " + part("box_blind_side_hole") + " -d 0,0,0 --out " + a),
      6);
  EXPECT_EQ(demold("render /nonexistent.step -d +z --out " + a), 3);
}

TEST_F(VisualCli, AnalyzeWritesPngAndGltfInOneGo) {
  const fs::path png = dir_ / "t.png", glb = dir_ / "t.glb",
                 js = dir_ / "t.json";
  ASSERT_EQ(demold("analyze " + part("t_slot") + " -d +z -q --json " +
                   js.string() + " --png " + png.string() +
                   " --views iso --size 320x240 --gltf " + glb.string()),
            0);
  EXPECT_EQ(png_size(slurp(png)), std::make_pair(320, 240));
  const std::string g = slurp(glb);
  ASSERT_GT(g.size(), 20u);
  EXPECT_EQ(g.substr(0, 4), "glTF");
  const uint32_t jlen = static_cast<unsigned char>(g[12]) |
                        (static_cast<unsigned char>(g[13]) << 8) |
                        (static_cast<unsigned char>(g[14]) << 16);
  const nlohmann::json doc = nlohmann::json::parse(g.substr(20, jlen));
  const nlohmann::json report = nlohmann::json::parse(slurp(js));
  std::map<int, std::string> element;
  for (const auto& f : report["solids"][0]["faces"])
    element[f["id"]] = f["element"];
  int nodes = 0, loops = 0;
  for (const auto& n : doc["nodes"]) {
    if (!n.contains("mesh")) continue;
    if (n["extras"].contains("parting_loop")) {
      // The parting line's loops, drawn as lines.
      ++loops;
      const int m = n["mesh"];
      EXPECT_EQ(doc["meshes"][m]["primitives"][0]["mode"], 1);
      continue;
    }
    ++nodes;
    EXPECT_EQ(n["extras"]["element"], element.at(n["extras"]["face_id"]));
  }
  EXPECT_EQ(nodes, static_cast<int>(element.size()));
  EXPECT_EQ(loops, static_cast<int>(
                       report["solids"][0]["parting_line"]["loops"].size()));
  EXPECT_GT(loops, 0);
  EXPECT_EQ(demold("analyze " + part("t_slot") +
                   " -d +z -q --png /nonexistent/x.png"),
            2);
}

TEST_F(VisualCli, HtmlReportOfAScreenedCatalogue) {
  const fs::path cat = dir_ / "catalogue";
  fs::create_directories(cat);
  for (const char* name : {"box_blind_side_hole", "t_slot", "plain_box"})
    fs::copy_file(part(name), cat / (std::string(name) + ".step"));
  std::ofstream(cat / "broken.step") << "not a step file\n";
  const fs::path db = dir_ / "results.db", html = dir_ / "html";
  ASSERT_EQ(demold("screen " + cat.string() + " -o " + db.string() +
                   " -j 2 --thumbnails"),
            0);
  ASSERT_EQ(demold("report " + db.string() + " --html " + html.string()), 0);
  const std::string index = slurp(html / "index.html");
  ASSERT_FALSE(index.empty());
  // One row per part (4 files, each one solid or one error row), with a
  // thumbnail for each analysed part, and a page per part.
  const std::regex row("<tr class=\"(ok|error)\"");
  const auto rows =
      std::distance(std::sregex_iterator(index.begin(), index.end(), row),
                    std::sregex_iterator());
  EXPECT_EQ(rows, 4);
  const std::regex img("src=\"(img/[0-9]+\\.png)\"");
  int thumbs = 0;
  for (auto it = std::sregex_iterator(index.begin(), index.end(), img);
       it != std::sregex_iterator(); ++it) {
    ++thumbs;
    EXPECT_EQ(png_size(slurp(html / (*it)[1].str())).first, 960);
  }
  EXPECT_EQ(thumbs, 3);
  EXPECT_EQ(index.find("http"), std::string::npos);  // nothing from the network
  int pages = 0;
  fs::path t_slot_page;
  for (const auto& e : fs::directory_iterator(html))
    if (e.path().filename().string().rfind("part-", 0) == 0) {
      ++pages;
      const std::string page = slurp(e.path());
      EXPECT_NE(page.find("id=\"faces\""), std::string::npos);
      EXPECT_NE(page.find("id=\"features\""), std::string::npos);
      if (page.find("<h1>t_slot.step") != std::string::npos)
        t_slot_page = e.path();
      // Every analysed part has its 3D view, from files beside the pages.
      if (page.find("<td>status</td><td>ok</td>") != std::string::npos) {
        EXPECT_NE(page.find("id=\"view3d\""), std::string::npos);
        const std::regex model("src=\"(model/[0-9]+)\\.js\"");
        std::smatch m;
        ASSERT_TRUE(std::regex_search(page, m, model)) << e.path();
        EXPECT_EQ(slurp(html / (m[1].str() + ".glb")).substr(0, 4), "glTF");
      }
    }
  EXPECT_EQ(pages, 4);
  ASSERT_FALSE(t_slot_page.empty());
  for (const char* f :
       {"three.min.js", "GLTFLoader.js", "OrbitControls.js", "LICENSE"})
    EXPECT_GT(fs::file_size(html / "viewer" / f), 1000u) << f;

  // In a real browser (scripts/install-deps.sh installs Debian's chromium):
  // the script ran, every row is shown, every thumbnail decoded; the table
  // filters; the part page draws its 3D view. Screenshots for people.
  const char* chromium = "/usr/bin/chromium";
  ASSERT_TRUE(fs::exists(chromium))
      << "no " << chromium << ": run scripts/install-deps.sh";
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --disable-background-networking "
      "--disable-component-update --disable-sync --no-first-run "
      "--virtual-time-budget=5000 --user-data-dir=" +
      (dir_ / "chrome").string();
  auto dump = [&](const std::string& url) {
    const fs::path dom = dir_ / "dom.html";
    EXPECT_EQ(sh(std::string(chromium) + flags + " --dump-dom '" + url + "' >" +
                 dom.string() + " 2>/dev/null"),
              0);
    return slurp(dom);
  };
  const std::string url =
      "file://" + fs::absolute(html / "index.html").string();
  const std::string d = dump(url);
  EXPECT_NE(d.find("<span id=\"shown\">4</span>"), std::string::npos);
  EXPECT_NE(d.find("data-images-loaded=\"3\""), std::string::npos);
  EXPECT_NE(d.find("data-images-total=\"3\""), std::string::npos);
  // Filtered by text and by status (a link sets the filter).
  EXPECT_NE(dump(url + "#filter=t_slot").find("<span id=\"shown\">1</span>"),
            std::string::npos);
  EXPECT_NE(dump(url + "#status=error").find("<span id=\"shown\">1</span>"),
            std::string::npos);
  EXPECT_NE(
      dump(url + "#filter=.step&status=ok").find("<span id=\"shown\">3</span>"),
      std::string::npos);
  // The 3D view: drawn, a mesh per face at least (two for a partial face),
  // and the part covers a good share of the view.
  const std::string part_url = "file://" + fs::absolute(t_slot_page).string();
  const std::string p = dump(part_url);
  EXPECT_NE(p.find("data-viewer=\"rendered\""), std::string::npos)
      << p.substr(0, 400);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(p, m, std::regex("data-viewer-meshes=\"([0-9]+)\"")));
  const size_t table = p.find("id=\"faces\"");
  ASSERT_NE(table, std::string::npos);
  const std::string face_rows =
      p.substr(table, p.find("</table>", table) - table);
  const std::regex face_row("<tr><td class=\"num\">");
  const int faces = static_cast<int>(std::distance(
      std::sregex_iterator(face_rows.begin(), face_rows.end(), face_row),
      std::sregex_iterator()));
  EXPECT_GE(std::stoi(m[1]), faces);
  EXPECT_GT(faces, 5);
  std::smatch px, size;
  ASSERT_TRUE(
      std::regex_search(p, px, std::regex("data-viewer-pixels=\"([0-9]+)\"")));
  ASSERT_TRUE(
      std::regex_search(p, size, std::regex("data-viewer-size=\"([0-9]+)\"")));
  EXPECT_GT(std::stod(px[1]), 0.05 * std::stod(size[1]))
      << px[1] << " of " << size[1];
  EXPECT_LT(std::stod(px[1]), 0.9 * std::stod(size[1]))
      << px[1] << " of " << size[1];
  for (const auto& [page, name] : {std::make_pair(url, "report.png"),
                                   std::make_pair(part_url, "part.png")}) {
    const fs::path shot = dir_ / name;
    ASSERT_EQ(sh(std::string(chromium) + flags +
                 " --window-size=1280,1000 --screenshot=" + shot.string() +
                 " " + page + " >/dev/null 2>&1"),
              0);
    EXPECT_EQ(png_size(slurp(shot)), std::make_pair(1280, 1000));
    if (const char* out = std::getenv("DEMOLD_RENDER_OUT"))
      fs::copy_file(shot, fs::path(out) / name,
                    fs::copy_options::overwrite_existing);
  }
}

}  // namespace
