// Showing an analysis: pictures of the classified part (render.hpp), a
// glTF (.glb) export with per-face classes, and the HTML report of a
// screened catalogue.
#pragma once

#include <string>
#include <vector>

#include "demold/analyze.hpp"
#include "demold/render.hpp"

namespace demold {

/// Colour of each mold element in pictures and glTF materials.
Rgb element_colour(Element e);
/// The colour of the blocked part of a partially accessible face (drawn
/// hatched).
Rgb blocked_colour();

/// The element a face is shown as: its feature's group (core, cavity,
/// core/cavity, additional) or side core for an undercut feature, else the
/// classification's element.
Element display_element(const SolidReport& solid, FaceId face);

/// Per triangle of solid.part.mesh: 1 where the triangle belongs to the
/// blocked part of a partially accessible face. Decided per triangle from
/// the rays' samples: every sample of a partial region is traced again
/// along its direction(s) (+d, -d or both as in the classification), and a
/// triangle takes the result of the sample nearest its centroid.
std::vector<uint8_t> blocked_triangles(const SolidReport& solid,
                                       const Vec3& direction);

/// Per triangle of solid.part.mesh: the colour it is shown in (the
/// accessible part of a partial face in the colour of the side that frees
/// it: cavity for positive, core for negative regions).
std::vector<Rgb> triangle_colours(const SolidReport& solid,
                                  const Vec3& direction,
                                  const std::vector<uint8_t>& blocked);

struct PictureOptions {
  std::vector<std::string> views = {"iso", "+d", "-d"};
  int width = 1440, height = 540;
};

/// The colour of each draft class in pictures (`--views draft`).
Rgb draft_colour(DraftClass c);

/// Parses "iso,+d,-d" (and "draft": colour the views by draft class) and
/// "WxH" (throws Error(kBadOption)).
std::vector<std::string> parse_views(const std::string& text);
void parse_size(const std::string& text, int& width, int& height);

/// Renders every solid of `report` together: classes, blocked parts, edges,
/// the parting direction, each undercut feature's release direction as an
/// arrow from the feature (labelled F<id>), and a legend.
Image render_report(const AnalysisReport& report, const PictureOptions& opts);

/// Binary glTF 2.0 of every solid: one node per face (mesh with one
/// primitive, two for a partial face: accessible and blocked triangles),
/// materials per element, vertices in mm under a root node scaled to
/// metres. Node extras: solid, face_id, surface, orientation, access,
/// element, shown_as, accessible_fraction, inaccessible_type, feature,
/// feature_type, each absent where the JSON report says null. Root extras:
/// schema "demold.gltf/1", input, direction. Written by tinygltf.
std::vector<uint8_t> report_glb(const AnalysisReport& report);
/// Writes report_glb to `path`; throws Error(kBadOption) when it cannot.
void write_glb(const AnalysisReport& report, const std::string& path);

/// Writes every solid's tagged mesh (--mesh-out, .ply or .om through
/// OpenMesh) with integer face properties per triangle: face_id, solid,
/// element and shown_as (Element: 0 cavity, 1 core, 2 core_cavity,
/// 3 side_core, 4 additional, 5 unknown), access (Access: 0 fully
/// accessible, 1 fully inaccessible, 2 partially accessible, 3 unknown),
/// orientation (Orientation: 0 positive, 1 negative, 2 perpendicular,
/// 3 dual, 4 unknown) and feature_id (0: none). Throws Error(kBadOption).
void write_mesh_out(const AnalysisReport& report, const std::string& path);

/// The HTML report of a results database: DIR/index.html (sortable,
/// filterable part table with thumbnails; #filter=TEXT&status=S in the URL
/// sets the filter), DIR/part-<id>.html (render, 3D view of the glTF, face
/// and feature tables), DIR/img/<id>.png and DIR/model/<id>.glb (and .js,
/// base64) from the database's `image` table (written by `demold screen
/// --thumbnails`), and DIR/viewer/: three.js, its glTF loader and orbit
/// controls and their licence, copied from DEMOLD_THREE_JS_DIR (Debian's
/// libjs-three; the pages say when it is missing). No network at view time.
/// Returns the number of part pages.
int write_html_report(const std::string& db_path, const std::string& dir);

}  // namespace demold
