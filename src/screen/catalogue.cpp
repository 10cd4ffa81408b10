// Screening inputs: folders and manifests into a sorted catalogue, stable
// shards, and content hashes for resuming.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "demold/error.hpp"
#include "demold/file_format.hpp"
#include "demold/mesh.hpp"
#include "demold/screen.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;

bool is_part_file(const fs::path& p) {
  return file_format_of(p.string()) != FileFormat::kUnknown;
}

uint64_t fnv1a(const char* data, size_t n,
               uint64_t h = 1469598103934665603ull) {
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::vector<CatalogueEntry> collect_catalogue(
    const std::vector<std::string>& inputs) {
  std::vector<CatalogueEntry> out;
  for (const std::string& input : inputs) {
    const fs::path p(input);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      // Recursive. A folder named like a part ("x.step/") is listed too: the
      // user named it as one, and it gets its error row. Unreadable
      // subfolders are skipped.
      for (auto it = fs::recursive_directory_iterator(
               p, fs::directory_options::skip_permission_denied, ec);
           it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (ec) break;
        if (is_part_file(it->path()))
          out.push_back({it->path().lexically_normal().string(), ""});
      }
    } else if (fs::exists(p, ec)) {
      if (is_part_file(p)) {
        out.push_back({p.lexically_normal().string(), ""});
        continue;
      }
      std::ifstream in(p);
      if (!in)
        throw Error(ErrorKind::kUnreadableFile,
                    "cannot read manifest '" + input + "'");
      const fs::path base = p.parent_path();
      for (std::string line; std::getline(in, line);) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::string path, direction;
        if (!(words >> path)) continue;
        words >> direction;
        fs::path part(path);
        if (part.is_relative()) part = base / part;
        out.push_back({part.lexically_normal().string(), direction});
      }
    } else {
      throw Error(ErrorKind::kUnreadableFile,
                  "no such file or folder '" + input + "'");
    }
  }
  // One entry per part and direction: a manifest that lists a part twice
  // with two directions asks for two results.
  std::stable_sort(out.begin(), out.end(),
                   [](const CatalogueEntry& a, const CatalogueEntry& b) {
                     return a.path < b.path ||
                            (a.path == b.path && a.direction < b.direction);
                   });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const CatalogueEntry& a, const CatalogueEntry& b) {
                          return a.path == b.path && a.direction == b.direction;
                        }),
            out.end());
  return out;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string count = text.substr(slash + 1);
    s.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw Error(ErrorKind::kBadParameter,
                "--shard must be I/N with 1 <= I <= N, not '" + text + "'");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw Error(ErrorKind::kBadParameter,
                "--shard must be I/N with 1 <= I <= N, not '" + text + "'");
  return s;
}

Shard shard_from_environment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return {};
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  Shard s;
  s.count = std::atoi(count);
  s.index = std::atoi(id) - (min ? std::atoi(min) : 0) + 1;
  if (s.count < 1 || s.index < 1 || s.index > s.count) return {};
  return s;
}

bool in_shard(const std::string& path, const Shard& shard) {
  if (shard.count <= 1) return true;
  // Hash of the file name relative to nothing but itself: the same entry
  // lands in the same shard on every node.
  return fnv1a(path.data(), path.size()) % shard.count ==
         static_cast<uint64_t>(shard.index - 1);
}

std::string content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  uint64_t h = 1469598103934665603ull;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a(buf, static_cast<size_t>(in.gcount()), h);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace demold
