#include "terrain/octomap_terrain.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <system_error>
#include <stdexcept>

#include "common/write_all.hpp"

namespace pab::terrain {
namespace {

// OctoMap reports on stderr (fprintf and std::cerr) while it reads or writes a file;
// its findings reach the user as our InputError instead. Single-threaded use
// only: it points file descriptor 2 at /dev/null for its lifetime.
class StderrSilenced {
 public:
  StderrSilenced() {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~StderrSilenced() {
    std::cerr.flush();
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  StderrSilenced(const StderrSilenced&) = delete;
  StderrSilenced& operator=(const StderrSilenced&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

std::unique_ptr<octomap::OcTree> makeBumpTerrain(const BumpTerrainParams& p) {
  auto tree = std::make_unique<octomap::OcTree>(p.resolution);
  const double r = p.resolution;
  const long voxels_per_tile = wholeVoxels(p.tile, r);
  const long levels = wholeVoxels(p.max_height, r);
  // Whole tiles covering the extent, counted to a part in 1e6 of a tile as
  // wholeVoxels counts voxels: 2.1 / 0.3 divides to 7.000000000000001, and
  // a bare ceil made that 8 tiles (2.4 m) instead of 7.
  const long tiles = static_cast<long>(std::ceil(p.extent / p.tile - 1e-6));
  const double start = -0.5 * static_cast<double>(tiles) * p.tile;
  // The raw 64-bit draws, reduced by modulo: the same map on every standard
  // library (std::uniform_int_distribution is implementation-defined).
  std::mt19937_64 rng(p.seed);
  for (long ty = 0; ty < tiles; ++ty) {
    for (long tx = 0; tx < tiles; ++tx) {
      const long level = static_cast<long>(rng() % static_cast<std::uint64_t>(levels + 1));
      const double cx = start + (static_cast<double>(tx) + 0.5) * p.tile;
      const double cy = start + (static_cast<double>(ty) + 0.5) * p.tile;
      const double reach = 0.5 * p.tile + p.clear_half_width;
      if (level == 0 || (std::abs(cx) < reach && std::abs(cy) < reach)) continue;
      for (long vy = 0; vy < voxels_per_tile; ++vy)
        for (long vx = 0; vx < voxels_per_tile; ++vx)
          for (long vz = 0; vz < level; ++vz) {
            const octomap::point3d centre(
                static_cast<float>(start + static_cast<double>(tx * voxels_per_tile + vx) * r + 0.5 * r),
                static_cast<float>(start + static_cast<double>(ty * voxels_per_tile + vy) * r + 0.5 * r),
                static_cast<float>((static_cast<double>(vz) + 0.5) * r));
            tree->updateNode(tree->coordToKey(centre), true);
          }
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

std::unique_ptr<octomap::OcTree> readTerrainFile(const std::string& path, const SourceLocation& where) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(where, "terrain file '" + path + "' does not exist");
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  bool read = false;
  {
    const StderrSilenced quiet;
    read = tree->readBinary(path);
  }
  if (!read)
    throw InputError(where, "terrain file '" + path + "' is not an OctoMap binary (.bt) file");
  return tree;
}

namespace {

std::runtime_error cannotWrite(const std::filesystem::path& path, const std::error_code& error) {
  return std::runtime_error("cannot write terrain file '" + path.string() + "': " + error.message());
}

// `bytes` to the new file `tmp` beside `target`, flushed to disk; removed on
// failure. Errors name the target, the file the user asked for.
void writeTemporary(const std::filesystem::path& tmp, const std::filesystem::path& target, const std::string& bytes) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw cannotWrite(target, {errno, std::generic_category()});
  int error = pab::writeAll(fd, bytes.data(), bytes.size()) ? 0 : errno;
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    throw cannotWrite(target, {error, std::generic_category()});
  }
}

}  // namespace

void writeTerrainFile(const octomap::OcTree& tree, const std::string& path) {
  // writeBinary prunes, hence the copy of a const tree.
  octomap::OcTree copy(tree);
  std::ostringstream bytes;
  bool written = false;
  {
    const StderrSilenced quiet;  // its " done." is OctoMap's debug output, not ours
    written = copy.writeBinary(bytes);
  }
  if (!written) throw std::runtime_error("cannot write terrain file '" + path + "': OctoMap could not encode it");
  // A temporary beside the map, then a hard link to its name: a failure
  // leaves no partial map, and a map that appeared meanwhile is not replaced.
  const std::filesystem::path target(path);
  const std::filesystem::path tmp =
      target.parent_path() / ("." + target.filename().string() + "." + std::to_string(::getpid()) + ".tmp");
  writeTemporary(tmp, target, bytes.str());
  const bool linked = ::link(tmp.c_str(), target.c_str()) == 0;
  const std::error_code error(linked ? 0 : errno, std::generic_category());
  ::unlink(tmp.c_str());
  if (!linked) throw cannotWrite(target, error);
}

HeightGrid heightGridFromOcTree(const octomap::OcTree& tree) {
  HeightGrid grid;
  grid.resolution = tree.getResolution();
  if (tree.size() == 0) return grid;
  double min_x = 0, min_y = 0, min_z = 0, max_x = 0, max_y = 0, max_z = 0;
  tree.getMetricMin(min_x, min_y, min_z);
  tree.getMetricMax(max_x, max_y, max_z);
  const double r = grid.resolution;
  grid.x0 = std::floor(min_x / r + 1e-6) * r;
  grid.y0 = std::floor(min_y / r + 1e-6) * r;
  grid.nx = std::max(0, static_cast<int>(std::lround((max_x - grid.x0) / r)));
  grid.ny = std::max(0, static_cast<int>(std::lround((max_y - grid.y0) / r)));
  grid.top.assign(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny), 0.0);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = 0.5 * it.getSize();
    const double top = it.getZ() + half;
    // The cells whose centres the leaf covers.
    const int i0 = std::max(0, static_cast<int>(std::lround((it.getX() - half - grid.x0) / r)));
    const int i1 = std::min(grid.nx, static_cast<int>(std::lround((it.getX() + half - grid.x0) / r)));
    const int j0 = std::max(0, static_cast<int>(std::lround((it.getY() - half - grid.y0) / r)));
    const int j1 = std::min(grid.ny, static_cast<int>(std::lround((it.getY() + half - grid.y0) / r)));
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        double& cell = grid.top[static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(i)];
        cell = std::max(cell, top);
      }
  }
  return grid;
}

}  // namespace pab::terrain
