// Pictures in the results database: table `image(part_id, png, glb)`, one
// PNG and one binary glTF per part row, written by `demold screen
// --thumbnails` (glb is NULL in databases made before it).
#pragma once

#include <string>

#include "results_db.hpp"

namespace demold {

void create_image_table(SqliteDb& db);

/// Stores the PNG file at `png_path` and the glTF at `glb_path` (NULL when
/// missing) for every part row of `outcome` in run `run_id` (0: any run)
/// that has no picture yet (a file's solids share one picture and model).
/// Does nothing when the PNG is missing or empty.
void record_part_image(SqliteDb& db, int64_t run_id, const PartOutcome& outcome,
                       const std::string& png_path,
                       const std::string& glb_path);

/// True when (path, hash, options) has an ok row without a picture.
bool part_lacks_image(SqliteDb& db, const std::string& path,
                      const std::string& hash, const std::string& options_key);

}  // namespace demold
