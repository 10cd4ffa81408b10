// `demold report DB --html DIR`: a self-contained browsable report of a
// screened catalogue (inline CSS and JS, local images, no network).
#include <sqlite3.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "demold/error.hpp"
#include "demold/visual.hpp"
#include "results_db.hpp"
#include "results_images.hpp"

namespace demold {

void create_image_table(SqliteDb& db) {
  db.exec(
      "CREATE TABLE IF NOT EXISTS image (part_id INTEGER PRIMARY KEY "
      "REFERENCES part(id), png BLOB, glb BLOB)");
  bool has_glb = false;
  {
    SqliteStatement st(db.handle(), "PRAGMA table_info(image)");
    while (st.step()) has_glb |= st.column_text(1) == "glb";
  }
  if (!has_glb) db.exec("ALTER TABLE image ADD COLUMN glb BLOB");
}

namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)),
                     std::istreambuf_iterator<char>());
}

}  // namespace

void record_part_image(SqliteDb& db, int64_t run_id, const PartOutcome& o,
                       const std::string& png_path,
                       const std::string& glb_path) {
  const std::string bytes = file_bytes(png_path);
  if (bytes.empty()) return;
  const std::string glb = file_bytes(glb_path);
  create_image_table(db);
  SqliteStatement ids(db.handle(),
                      "SELECT id FROM part WHERE (?1 = 0 OR run_id = ?1) AND "
                      "path = ?2 AND content_hash = ?3 AND options_key = ?4 "
                      "AND status = 'ok' AND id NOT IN (SELECT part_id FROM "
                      "image)");
  ids.bind(1, run_id).bind(2, o.path).bind(3, o.hash).bind(4, o.options_key);
  std::vector<int64_t> rows;
  while (ids.step()) rows.push_back(ids.column_int(0));
  for (int64_t id : rows) {
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(
        db.handle(),
        "INSERT OR REPLACE INTO image (part_id, png, glb) VALUES (?, ?, ?)", -1,
        &st, nullptr);
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_blob(st, 2, bytes.data(), static_cast<int>(bytes.size()),
                      SQLITE_TRANSIENT);
    if (!glb.empty())
      sqlite3_bind_blob(st, 3, glb.data(), static_cast<int>(glb.size()),
                        SQLITE_TRANSIENT);
    const int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
      throw Error(ErrorKind::kInternal, std::string("cannot store picture: ") +
                                           sqlite3_errmsg(db.handle()));
  }
}

bool part_lacks_image(SqliteDb& db, const std::string& path,
                      const std::string& hash, const std::string& options_key) {
  create_image_table(db);
  SqliteStatement st(db.handle(),
                     "SELECT 1 FROM part WHERE path = ? AND content_hash = ? "
                     "AND options_key = ? AND status = 'ok' AND id NOT IN "
                     "(SELECT part_id FROM image) LIMIT 1");
  st.bind(1, path).bind(2, hash).bind(3, options_key);
  return st.step();
}

namespace {

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string cell(const SqliteStatement& st, int c, int precision = 3) {
  if (st.column_is_null(c)) return "";
  if (st.column_type(c) == SQLITE_FLOAT) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", precision, st.column_double(c));
    return buf;
  }
  return esc(st.column_text(c));
}

bool table_exists(SqliteDb& db, const std::string& name) {
  SqliteStatement st(
      db.handle(),
      "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  st.bind(1, name);
  return st.step();
}

// --- The 3D view: three.js (Debian's libjs-three) copied to DIR/viewer/,
// each part's glTF as DIR/model/<id>.glb and as base64 in DIR/model/<id>.js
// (a page opened from file:// may not fetch a file; it may run a script).

// The three.js files the viewer needs, relative to the three.js folder.
const char* kViewerFiles[] = {"build/three.min.js",
                              "examples/js/loaders/GLTFLoader.js",
                              "examples/js/controls/OrbitControls.js"};

std::string three_js_dir() {
  const char* env = std::getenv("DEMOLD_THREE_JS_DIR");
  return env && *env ? env : DEMOLD_THREE_JS_DIR;
}

// Copies the viewer and its licence to DIR/viewer; false when three.js is
// not installed (the pages then say so instead of showing the 3D view).
bool copy_viewer(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path from = three_js_dir();
  std::error_code ec;
  for (const char* f : kViewerFiles)
    if (from.empty() || !fs::exists(from / f, ec)) return false;
  fs::create_directories(dir / "viewer", ec);
  for (const char* f : kViewerFiles)
    fs::copy_file(from / f, dir / "viewer" / fs::path(f).filename(),
                  fs::copy_options::overwrite_existing, ec);
  for (const fs::path& licence :
       {from / "LICENSE", fs::path("/usr/share/doc/libjs-three/copyright")})
    if (fs::exists(licence, ec)) {
      fs::copy_file(licence, dir / "viewer" / "LICENSE",
                    fs::copy_options::overwrite_existing, ec);
      break;
    }
  return !ec;
}

std::string base64(const void* data, size_t n) {
  static const char* abc =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (size_t i = 0; i < n; i += 3) {
    const uint32_t v = (p[i] << 16) | (i + 1 < n ? p[i + 1] << 8 : 0) |
                       (i + 2 < n ? p[i + 2] : 0);
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < n ? abc[(v >> 6) & 63] : '=';
    out += i + 2 < n ? abc[v & 63] : '=';
  }
  return out;
}

// Renders window.demoldModel (a GLB in base64) with orbit controls, viewed
// from the side of d, d up. When drawn, <body> gets data-viewer="rendered",
// the meshes' count and the count of pixels that are not background.
const char* kViewerScript = R"js(
(function(){
var el=document.getElementById('view3d');
function fail(m){el.textContent='3D view: '+m;document.body.setAttribute('data-viewer','failed: '+m);}
if(!window.THREE||!THREE.GLTFLoader||!THREE.OrbitControls){fail('viewer scripts missing');return;}
if(!window.demoldModel){fail('no model');return;}
var s=atob(window.demoldModel),bytes=new Uint8Array(s.length);
for(var i=0;i<s.length;i++)bytes[i]=s.charCodeAt(i);
var renderer;
try{renderer=new THREE.WebGLRenderer({antialias:true,preserveDrawingBuffer:true});}
catch(e){fail('no WebGL in this browser');return;}
var w=el.clientWidth||800,h=el.clientHeight||480;
renderer.setSize(w,h);renderer.setClearColor(0xffffff,1);el.appendChild(renderer.domElement);
var scene=new THREE.Scene();scene.add(new THREE.HemisphereLight(0xffffff,0x777777,0.8));
var camera=new THREE.PerspectiveCamera(35,w/h,0.001,1000);
var sun=new THREE.DirectionalLight(0xffffff,0.7);sun.position.set(0.5,1,1);camera.add(sun);scene.add(camera);
new THREE.GLTFLoader().parse(bytes.buffer,'',function(g){
  scene.add(g.scene);
  var root=g.scene.children[0],dv=(root&&root.userData.direction)||[0,0,1];
  var d=new THREE.Vector3(dv[0],dv[1],dv[2]).normalize();
  var u=new THREE.Vector3(1,0,0);if(Math.abs(d.x)>0.9)u.set(0,1,0);
  u.sub(d.clone().multiplyScalar(u.dot(d))).normalize();
  var v=new THREE.Vector3().crossVectors(d,u);
  var box=new THREE.Box3().setFromObject(g.scene),c=box.getCenter(new THREE.Vector3());
  var r=box.getSize(new THREE.Vector3()).length()/2||1;
  var eye=u.multiplyScalar(1).add(v.multiplyScalar(-0.8)).add(d.clone().multiplyScalar(0.7)).normalize();
  camera.position.copy(c).add(eye.multiplyScalar(3.3*r));camera.up.copy(d);
  camera.near=r/50;camera.far=r*50;camera.updateProjectionMatrix();camera.lookAt(c);
  var controls=new THREE.OrbitControls(camera,renderer.domElement);controls.target.copy(c);controls.update();
  function draw(){renderer.render(scene,camera);}
  controls.addEventListener('change',draw);draw();
  var meshes=0;g.scene.traverse(function(o){if(o.isMesh)meshes++;});
  var gl=renderer.getContext(),px=new Uint8Array(4*gl.drawingBufferWidth*gl.drawingBufferHeight);
  gl.readPixels(0,0,gl.drawingBufferWidth,gl.drawingBufferHeight,gl.RGBA,gl.UNSIGNED_BYTE,px);
  var drawn=0;for(var k=0;k<px.length;k+=4)if(px[k]<245||px[k+1]<245||px[k+2]<245)drawn++;
  document.body.setAttribute('data-viewer-meshes',meshes);
  document.body.setAttribute('data-viewer-pixels',drawn);
  document.body.setAttribute('data-viewer-size',gl.drawingBufferWidth*gl.drawingBufferHeight);
  document.body.setAttribute('data-viewer','rendered');
},function(e){fail('cannot read the model: '+e);});
})();
)js";

// The part page's 3D view, or a line saying why there is none.
std::string viewer_html(const std::string& model_base, bool have_model,
                        bool have_viewer) {
  if (!have_model)
    return "<p>No 3D view: screen with --thumbnails to store the model.</p>\n";
  if (!have_viewer)
    return "<p>No 3D view: three.js is not installed (Debian: libjs-three); "
           "the model is <a href=\"" +
           model_base + ".glb\">" + model_base + ".glb</a>.</p>\n";
  std::string out =
      "<h2>3D view</h2>\n<p><small>drag to turn, wheel to zoom, right-drag to "
      "pan; <a href=\"" +
      model_base +
      ".glb\">the glTF</a></small></p>\n"
      "<div id=\"view3d\" style=\"width:100%;max-width:960px;height:480px;"
      "border:1px solid #ccc\"></div>\n";
  for (const char* f : kViewerFiles)
    out += "<script src=\"viewer/" +
           std::filesystem::path(f).filename().string() + "\"></script>\n";
  out += "<script src=\"" + model_base + ".js\"></script>\n<script>" +
         std::string(kViewerScript) + "</script>\n";
  return out;
}

// DIR/model/<id>.glb and DIR/model/<id>.js (the same bytes in base64).
bool write_model(const std::string& dir, int64_t id, const void* glb, int n) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "model", ec);
  const fs::path base = fs::path(dir) / "model" / std::to_string(id);
  std::ofstream bin(base.string() + ".glb", std::ios::binary);
  bin.write(static_cast<const char*>(glb), n);
  std::ofstream js(base.string() + ".js");
  js << "window.demoldModel=\"" << base64(glb, static_cast<size_t>(n))
     << "\";\n";
  return bin && js;
}

const char* kStyle = R"css(
body{font-family:sans-serif;margin:1.2em;color:#222}
table{border-collapse:collapse;font-size:13px}
th,td{border:1px solid #ccc;padding:3px 6px;text-align:left;vertical-align:middle}
th{background:#f0f0f0;cursor:pointer;user-select:none;position:sticky;top:0}
th.asc::after{content:" \25B2"} th.desc::after{content:" \25BC"}
td.num{text-align:right;font-variant-numeric:tabular-nums}
tr.error td{background:#fff0f0}
img.thumb{width:240px;height:auto;display:block}
.controls{margin:.6em 0}
.controls input,.controls select{margin-right:1em;padding:2px}
.meta td:first-child{font-weight:bold}
)css";

// Sorting (click a header; numbers by value) and filtering (text and
// status) of the table with id "parts"; no library, no network.
const char* kScript = R"js(
(function(){
var table=document.getElementById('parts');
var body=table.tBodies[0];
var heads=table.tHead.rows[0].cells;
function key(row,i){var c=row.cells[i];var v=c.getAttribute('data-v');
  if(v===null)v=c.textContent;var n=parseFloat(v);
  return (v!==''&&!isNaN(n)&&isFinite(v))?n:v.toLowerCase();}
for(var i=0;i<heads.length;i++){(function(i){heads[i].addEventListener('click',function(){
  var asc=!heads[i].classList.contains('asc');
  for(var j=0;j<heads.length;j++)heads[j].classList.remove('asc','desc');
  heads[i].classList.add(asc?'asc':'desc');
  var rows=Array.prototype.slice.call(body.rows);
  rows.sort(function(a,b){var x=key(a,i),y=key(b,i);
    if(typeof x!==typeof y){x=String(x);y=String(y);}
    return (x<y?-1:x>y?1:0)*(asc?1:-1);});
  rows.forEach(function(r){body.appendChild(r);});});})(i);}
var text=document.getElementById('filter'),status=document.getElementById('status'),
    sc=document.getElementById('sidecores');
// index.html#filter=TEXT&status=ok|error: a filtered view to link to.
var q=/[#&]filter=([^&]*)/.exec(location.hash),st=/[#&]status=([^&]*)/.exec(location.hash);
if(q)text.value=decodeURIComponent(q[1]);if(st)status.value=decodeURIComponent(st[1]);
function apply(){var t=text.value.toLowerCase(),s=status.value,k=sc.value;var shown=0;
  Array.prototype.forEach.call(body.rows,function(r){
    var ok=(!t||r.textContent.toLowerCase().indexOf(t)>=0)&&
           (!s||r.getAttribute('data-status')===s)&&
           (!k||(k==='0'?r.getAttribute('data-sidecores')==='0':
                 parseInt(r.getAttribute('data-sidecores')||'0')>0));
    r.style.display=ok?'':'none';if(ok)shown++;});
  document.getElementById('shown').textContent=shown;}
text.addEventListener('input',apply);status.addEventListener('change',apply);
sc.addEventListener('change',apply);apply();
window.addEventListener('load',function(){var im=document.querySelectorAll('img.thumb');
  var n=0;im.forEach(function(i){if(i.complete&&i.naturalWidth>0)n++;});
  document.body.setAttribute('data-images-total',im.length);
  document.body.setAttribute('data-images-loaded',n);});
})();
)js";

}  // namespace

int write_html_report(const std::string& db_path, const std::string& dir) {
  {
    std::ifstream probe(db_path);
    if (!probe)
      throw Error(ErrorKind::kUnreadableFile,
                  "cannot read database '" + db_path + "'");
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "img", ec);
  if (ec)
    throw Error(ErrorKind::kWriteFailed,
                "cannot create '" + dir + "': " + ec.message());
  SqliteDb db(db_path);
  const bool have_images = table_exists(db, "image");

  // Pictures and models first: which parts have one.
  std::map<int64_t, bool> has_image, has_model;
  if (have_images) {
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(
        db.handle(),
        ("SELECT part_id, png, " +
         select_columns(db, "main", "image", {"glb"}) + " FROM image")
            .c_str(),
        -1, &st, nullptr);
    while (sqlite3_step(st) == SQLITE_ROW) {
      const int64_t id = sqlite3_column_int64(st, 0);
      const void* data = sqlite3_column_blob(st, 1);
      const int n = sqlite3_column_bytes(st, 1);
      if (!data || n <= 0) continue;
      std::ofstream out(fs::path(dir) / "img" / (std::to_string(id) + ".png"),
                        std::ios::binary);
      out.write(static_cast<const char*>(data), n);
      has_image[id] = static_cast<bool>(out);
      const void* glb = sqlite3_column_blob(st, 2);
      const int glb_n = sqlite3_column_bytes(st, 2);
      if (glb && glb_n > 0) has_model[id] = write_model(dir, id, glb, glb_n);
    }
    sqlite3_finalize(st);
  }
  const bool have_viewer = !has_model.empty() && copy_viewer(dir);

  std::ostringstream rows;
  int count = 0, ok = 0, errors = 0;
  SqliteStatement parts(
      db.handle(),
      "SELECT id, path, solid_index, status, error_code, error, direction, "
      "mode, faces, undercut_faces, undercut_area_share, "
      "side_core_area_share, side_cores, ambiguous_faces, read_ms, "
      "tessellate_ms, rays_ms, total_ms, wall_ms, peak_rss_mb, "
      "release_directions FROM part ORDER BY path, solid_index");
  while (parts.step()) {
    ++count;
    const int64_t id = parts.column_int(0);
    const std::string status = parts.column_text(3);
    (status == "ok" ? ok : errors) += 1;
    const std::string page = "part-" + std::to_string(id) + ".html";
    const std::string name = fs::path(parts.column_text(1)).filename().string();
    const std::string img = "img/" + std::to_string(id) + ".png";
    const std::string sidecores =
        parts.column_is_null(12) ? "" : parts.column_text(12);
    const double share = parts.column_is_null(10) ? 0 : parts.column_double(10);
    char share_text[32];
    std::snprintf(share_text, sizeof share_text, "%.1f%%", 100 * share);
    rows << "<tr class=\"" << (status == "ok" ? "ok" : "error")
         << "\" data-status=\"" << esc(status) << "\" data-sidecores=\""
         << esc(sidecores) << "\">";
    rows << "<td>"
         << (has_image.count(id)
                 ? "<a href=\"" + page + "\"><img class=\"thumb\" src=\"" +
                       img + "\" alt=\"" + esc(name) + "\"></a>"
                 : "<span>no picture</span>")
         << "</td>";
    rows << "<td><a href=\"" << page << "\">" << esc(name) << "</a>"
         << (parts.column_is_null(2) ? "" : " #" + parts.column_text(2))
         << "<br><small>" << esc(parts.column_text(1)) << "</small></td>";
    rows << "<td>" << esc(status)
         << (status == "ok" ? "" : "<br><small>" + cell(parts, 5) + "</small>")
         << "</td>";
    rows << "<td class=\"num\">" << cell(parts, 8) << "</td>";
    rows << "<td class=\"num\">" << esc(sidecores) << "</td>";
    rows << "<td class=\"num\" data-v=\""
         << (parts.column_is_null(10) ? "" : std::to_string(share)) << "\">"
         << (parts.column_is_null(10) ? "" : share_text) << "</td>";
    rows << "<td class=\"num\">" << cell(parts, 13) << "</td>";
    rows << "<td class=\"num\">" << cell(parts, 17, 0) << "</td>";
    rows << "<td class=\"num\">" << cell(parts, 18, 0) << "</td>";
    rows << "<td>" << esc(parts.column_text(6)) << " "
         << esc(parts.column_text(7)) << "</td>";
    rows << "</tr>\n";

    // The part's own page.
    std::ofstream out(fs::path(dir) / page);
    out << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>"
        << esc(name) << " - demold</title><style>" << kStyle
        << "</style></head><body>\n";
    out << "<p><a href=\"index.html\">&larr; all parts</a></p>\n<h1>"
        << esc(name)
        << (parts.column_is_null(2) ? "" : " #" + parts.column_text(2))
        << "</h1>\n";
    if (has_image.count(id))
      out << "<p><img id=\"render\" src=\"" << img
          << "\" alt=\"render\" style=\"max-width:100%\"></p>\n";
    if (status == "ok")
      out << viewer_html("model/" + std::to_string(id), has_model.count(id),
                         have_viewer);
    out << "<table class=\"meta\">\n";
    const char* labels[] = {nullptr,
                            "path",
                            "solid",
                            "status",
                            "error code",
                            "error",
                            "direction",
                            "mode",
                            "faces",
                            "undercut faces",
                            "undercut area share",
                            "side-core area share",
                            "side cores",
                            "ambiguous faces",
                            "read ms",
                            "tessellate ms",
                            "rays ms",
                            "total ms",
                            "worker wall ms",
                            "peak RSS MB",
                            "release directions"};
    for (int c = 1; c <= 20; ++c)
      if (!parts.column_is_null(c))
        out << "<tr><td>" << labels[c] << "</td><td>" << cell(parts, c)
            << "</td></tr>\n";
    out << "</table>\n";
    {
      SqliteStatement fs_(db.handle(),
                          "SELECT face_id, surface, area, orientation, access, "
                          "inaccessible_type, boundary, accessible_fraction, "
                          "element, source, ambiguous, feature, " +
                              select_columns(db, "main", "face",
                                             {"draft_class", "draft_min_deg",
                                              "draft_max_deg"}) +
                              " FROM face WHERE part_id = ? ORDER BY face_id");
      fs_.bind(1, id);
      out << "<h2>Faces</h2>\n<table id=\"faces\"><thead><tr>";
      for (const char* h :
           {"face", "surface", "area mm²", "orientation", "access", "type",
            "boundary", "accessible", "element", "source", "ambiguous",
            "feature", "draft", "draft min °", "draft max °"})
        out << "<th>" << h << "</th>";
      out << "</tr></thead><tbody>\n";
      while (fs_.step()) {
        out << "<tr>";
        for (int c = 0; c < 15; ++c)
          out << "<td"
              << (fs_.column_type(c) == SQLITE_TEXT ? "" : " class=\"num\"")
              << ">" << cell(fs_, c, c == 2 ? 2 : 3) << "</td>";
        out << "</tr>\n";
      }
      out << "</tbody></table>\n";
    }
    {
      SqliteStatement ft(
          db.handle(),
          "SELECT feature_id, type, faces, release_direction, "
          "verified, stroke, projected_area, " +
              select_columns(db, "main", "feature",
                             {"side_action", "side_action_stroke"}) +
              " FROM feature WHERE part_id = ? ORDER BY "
              "feature_id");
      ft.bind(1, id);
      out << "<h2>Features</h2>\n<table id=\"features\"><thead><tr>";
      for (const char* h : {"feature", "type", "faces", "release direction",
                            "verified", "stroke mm", "projected area mm²",
                            "side action", "action stroke mm"})
        out << "<th>" << h << "</th>";
      out << "</tr></thead><tbody>\n";
      while (ft.step()) {
        out << "<tr>";
        for (int c = 0; c < 9; ++c)
          out << "<td"
              << (ft.column_type(c) == SQLITE_TEXT ? "" : " class=\"num\"")
              << ">" << cell(ft, c, 2) << "</td>";
        out << "</tr>\n";
      }
      out << "</tbody></table>\n";
    }
    out << "</body></html>\n";
    out.close();
    if (!out)
      throw Error(ErrorKind::kWriteFailed,
                  "cannot write '" + (fs::path(dir) / page).string() + "'");
  }

  std::ofstream index(fs::path(dir) / "index.html");
  index << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>demold "
           "report</title><style>"
        << kStyle << "</style></head><body>\n";
  index << "<h1>demold report</h1>\n<p>"
        << esc(fs::path(db_path).filename().string()) << ": " << count
        << " rows, " << ok << " ok, " << errors << " errors"
        << (have_images ? "" : " (no pictures: screen with --thumbnails)")
        << "</p>\n";
  index
      << "<div class=\"controls\">filter <input id=\"filter\" type=\"search\" "
         "placeholder=\"name, status, error...\"> status <select id=\"status\">"
         "<option value=\"\">all</option><option value=\"ok\">ok</option>"
         "<option value=\"error\">error</option></select> side cores <select "
         "id=\"sidecores\"><option value=\"\">any</option><option value=\"0\">"
         "none</option><option value=\"1\">some</option></select> <span "
         "id=\"shown\"></span> shown</div>\n";
  index << "<table id=\"parts\"><thead><tr><th>picture</th><th>part</th>"
           "<th>status</th><th>faces</th><th>side cores</th><th>undercut "
           "share</th>"
           "<th>ambiguous</th><th>analysis ms</th><th>wall ms</th>"
           "<th>direction, mode</th></tr></thead><tbody>\n"
        << rows.str() << "</tbody></table>\n<script>" << kScript
        << "</script>\n</body></html>\n";
  index.close();
  if (!index)
    throw Error(ErrorKind::kWriteFailed,
                "cannot write '" + dir + "/index.html'");
  return count;
}

}  // namespace demold
