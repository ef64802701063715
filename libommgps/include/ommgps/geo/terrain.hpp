#pragma once
// A DTM: any raster GDAL reads, in any CRS, queried in the route CRS with the bilinear
// interpolation of ALGORITHMS.md section 1.4 (DTMZ).
//
// Registration: node (i, j) is the centre of pixel (i, j). GDAL's geotransform always
// describes pixel corners (for AREA_OR_POINT=Point GeoTIFFs and ESRI ASCII xllcenter grids
// GDAL has already shifted it by half a cell), so the node lies at corner + (i + 0.5) cells.
// Points between the outermost node centres and the raster edge are outside: no extrapolation.
//
// Not thread-safe (the block cache is shared state); use one object per thread.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::geo {

struct TerrainOptions {
  int band = 1;                   // raster band holding heights
  std::size_t cache_blocks = 64;  // blocks kept in the LRU cache [R]
  int block_size = 256;           // pixels on a side of one cached block [R]
  // Bytes of the file's own decoded blocks (strips, tiles other than block_size) GDAL may
  // keep between reads: a file block under several of ours is then decoded once, not once
  // each (a stripped DTM crossed west-east re-read every strip per block). Past it GDAL's
  // copy of this band is dropped, so it never grows towards GDAL_CACHEMAX.
  std::size_t file_cache_bytes = std::size_t{16} << 20;
  std::vector<std::string> search_paths;  // extra PROJ grid folders for the CRS transform
};

struct TerrainStats {
  std::size_t queries = 0;
  std::size_t outside = 0;      // outside the node grid (or not transformable)
  std::size_t nodata = 0;       // at least one of the 4 nodes is NODATA
  std::size_t block_reads = 0;  // blocks read from the file (cache misses)
  // Block buffers allocated: at most cache_blocks, a read beyond that reuses an evicted one.
  std::size_t block_buffers = 0;
  // Bytes of those buffers: 4 a node for bands float holds exactly (8/16-bit integers,
  // Float32), 8 for the others (32-bit integers, Float64), whose values float would round.
  std::size_t cache_bytes = 0;
};

class Terrain {
 public:
  // query_crs: the CRS of the points passed to height(); empty = the raster's own CRS.
  // Throws InputError naming the file for an unreadable raster, a missing band, a rotated
  // or degenerate geotransform, or a raster without a CRS when query_crs is given.
  explicit Terrain(const std::string& path, const std::string& query_crs = "",
                   TerrainOptions options = {});
  ~Terrain();
  Terrain(Terrain&&) noexcept;
  Terrain& operator=(Terrain&&) noexcept;

  // Ground height at a point of the query CRS (m); nullopt outside or near NODATA.
  std::optional<double> height(const Vec2& en) const;

  const TerrainStats& stats() const;
  const std::string& path() const;
  const std::string& crsName() const;  // of the raster
  bool reprojects() const;             // queries are transformed into the raster's CRS
  int columns() const;
  int rows() const;
  Vec2 cellSize() const;  // raster units, both positive

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::geo
