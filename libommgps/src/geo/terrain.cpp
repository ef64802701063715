#include "ommgps/geo/terrain.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <sys/mman.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <list>
#include <mutex>
#include <new>
#include <unordered_map>
#include <unordered_set>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"

namespace ommgps::geo {
namespace {
struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

std::string wktOf(const OGRSpatialReference& srs) {
  char* text = nullptr;
  const char* options[] = {"FORMAT=WKT2_2019", nullptr};
  srs.exportToWkt(&text, options);
  std::string out = text ? text : "";
  CPLFree(text);
  return out;
}

// Whether float holds every value of a band type exactly (24-bit significand): such bands
// are cached as float, half the memory of double and no conversion when read.
bool floatIsExact(GDALDataType type) {
  return type == GDT_Byte || type == GDT_UInt16 || type == GDT_Int16 || type == GDT_Float32;
}

// A square tile of heights (raw band values), read in one RasterIO call into a buffer of
// block_size x block_size nodes (row stride block_size), so any buffer fits any block.
struct Block {
  int x0 = 0, y0 = 0, stride = 0;
  GDALDataType type = GDT_Float64;  // GDT_Float32 or GDT_Float64: what `data` holds
  std::byte* data = nullptr;        // in the Terrain's BufferArena; never zero-filled
  double at(int col, int row) const {
    const std::size_t k = static_cast<std::size_t>(row - y0) * stride + (col - x0);
    if (type == GDT_Float32) return load<float>(k);
    return load<double>(k);
  }
  template <typename T>
  double load(std::size_t k) const {
    T v;
    std::memcpy(&v, data + k * sizeof(T), sizeof(T));
    return v;
  }
};

// Block buffers carved from 2 MiB chunks that the kernel is asked to back with huge pages: on
// the bench VM a fresh 256 KB buffer in 4 KiB pages took 64 page faults, which cost about a
// third of what decoding its tile did. Buffers live as long as the Terrain (evicted ones are
// reused), so the arena only grows, by at most one partly used chunk beyond the cache bound.
class BufferArena {
 public:
  std::byte* take(std::size_t bytes) {
    if (used_ + bytes > chunk_bytes_) {
      chunk_bytes_ = (bytes + kChunk - 1) / kChunk * kChunk;
      chunks_.emplace_back(static_cast<std::byte*>(std::aligned_alloc(kChunk, chunk_bytes_)));
      if (!chunks_.back()) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
      madvise(chunks_.back().get(), chunk_bytes_, MADV_HUGEPAGE);  // advice: failure is fine
#endif
      used_ = 0;
    }
    std::byte* p = chunks_.back().get() + used_;
    used_ += bytes;
    return p;
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{2} << 20;  // x86-64 huge page
  struct Free {
    void operator()(std::byte* p) const { std::free(p); }
  };
  std::vector<std::unique_ptr<std::byte, Free>> chunks_;
  std::size_t chunk_bytes_ = 0, used_ = 0;
};
}  // namespace

struct Terrain::Impl {
  std::string path;
  std::unique_ptr<GDALDataset, DatasetCloser> dataset;
  GDALRasterBand* band = nullptr;
  TerrainOptions options;
  double gt[6] = {0, 1, 0, 0, 0, -1};
  int cols = 0, rows = 0;
  bool has_nodata = false;
  double nodata = 0.0;
  bool float32 = false;
  GDALDataType stored = GDT_Float64;              // the type of the cached node values
  bool file_blocks = false;                       // cache blocks are the file's own, in its type
  int file_bw = 0, file_bh = 0;                   // the file's block (tile or strip) size
  mutable std::unordered_set<long long> decoded;  // file blocks in GDAL's cache: y * across + x
  double scale = 1.0, offset = 0.0;
  std::string crs_name;
  std::optional<CrsTransform> to_raster;
  mutable TerrainStats stats;
  // LRU: most recently used block first; the map points into the list.
  mutable BufferArena arena;  // declared before the blocks that point into it
  mutable std::list<std::pair<long long, Block>> lru;
  mutable std::unordered_map<long long, std::list<std::pair<long long, Block>>::iterator> index;

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(path, problem); }

  void open() {
    static std::once_flag registered;
    std::call_once(registered, [] { GDALAllRegister(); });
    requireFile(path);
    CPLErrorReset();
    dataset.reset(GDALDataset::FromHandle(
        GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
    if (!dataset) {
      const std::string why = CPLGetLastErrorMsg();
      fail("cannot be read as a raster (" + (why.empty() ? "no GDAL raster driver" : why) + ")");
    }
    if (options.band < 1 || options.band > dataset->GetRasterCount()) {
      fail("has no band " + std::to_string(options.band) + " (it has " +
           std::to_string(dataset->GetRasterCount()) + ")");
    }
    band = dataset->GetRasterBand(options.band);
    cols = dataset->GetRasterXSize();
    rows = dataset->GetRasterYSize();
    if (cols < 2 || rows < 2) fail("needs at least 2 x 2 nodes for bilinear interpolation");
    if (dataset->GetGeoTransform(gt) != CE_None) fail("has no georeferencing (geotransform)");
    if (gt[2] != 0.0 || gt[4] != 0.0) fail("has a rotated geotransform, which is not supported");
    if (gt[1] == 0.0 || gt[5] == 0.0) fail("has a zero cell size");
    int has = 0;
    nodata = band->GetNoDataValue(&has);
    has_nodata = has != 0;
    float32 = band->GetRasterDataType() == GDT_Float32;
    stored = floatIsExact(band->GetRasterDataType()) ? GDT_Float32 : GDT_Float64;
    band->GetBlockSize(&file_bw, &file_bh);
    file_blocks = file_bw == options.block_size && file_bh == options.block_size &&
                  band->GetRasterDataType() == stored;
    scale = band->GetScale();
    offset = band->GetOffset();
  }

  void setupCrs(const std::string& query_crs) {
    const OGRSpatialReference* srs = dataset->GetSpatialRef();
    crs_name = srs ? srs->GetName() : "";
    if (query_crs.empty()) return;
    if (!srs) fail("has no CRS, so heights cannot be looked up for '" + query_crs + "' points");
    OGRSpatialReference query;
    query.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (query.SetFromUserInput(query_crs.c_str()) == OGRERR_NONE && query.IsSame(srs)) return;
    to_raster.emplace(query_crs, wktOf(*srs), options.search_paths);
  }

  bool isNodata(double v) const {
    if (std::isnan(v)) return true;
    if (!has_nodata) return false;
    return v == nodata || (float32 && static_cast<float>(v) == static_cast<float>(nodata));
  }

  // A buffer for the next block: the least recently used block's once the cache is full.
  Block freeBlock() const {
    if (lru.size() >= std::max<std::size_t>(1, options.cache_blocks)) {
      Block b = std::move(lru.back().second);
      index.erase(lru.back().first);
      lru.pop_back();
      return b;
    }
    const std::size_t bytes = static_cast<std::size_t>(options.block_size) * options.block_size *
                              GDALGetDataTypeSizeBytes(stored);
    ++stats.block_buffers;
    stats.cache_bytes += bytes;
    Block b;
    b.type = stored;
    b.stride = options.block_size;
    b.data = arena.take(bytes);
    return b;
  }

  // A file block decodes straight into the buffer (its edge blocks padded to the full size);
  // other layouts and types go through RasterIO, which converts and copies via GDAL's cache.
  bool readInto(Block& b, int bx, int by) const {
    if (file_blocks) return band->ReadBlock(bx, by, b.data) == CE_None;
    const int w = std::min(b.stride, cols - b.x0), h = std::min(b.stride, rows - b.y0);
    const int node_bytes = GDALGetDataTypeSizeBytes(b.type);
    keepFileBlocksWithin(b.x0, b.y0, w, h);
    return band->RasterIO(GF_Read, b.x0, b.y0, w, h, b.data, w, h, b.type, node_bytes,
                          static_cast<GSpacing>(b.stride) * node_bytes, nullptr) == CE_None;
  }

  // Before RasterIO decodes the file blocks under a window into GDAL's cache: drops GDAL's
  // copy of this band first if the window's blocks not decoded since the last drop would
  // take it past file_cache_bytes.
  void keepFileBlocksWithin(int x0, int y0, int w, int h) const {
    const long long across = (cols + file_bw - 1) / file_bw;
    std::vector<long long> window;
    for (int by = y0 / file_bh; by <= (y0 + h - 1) / file_bh; ++by) {
      for (int bx = x0 / file_bw; bx <= (x0 + w - 1) / file_bw; ++bx)
        window.push_back(by * across + bx);
    }
    const auto fresh = static_cast<std::size_t>(std::count_if(
        window.begin(), window.end(), [&](long long k) { return !decoded.count(k); }));
    const std::size_t block_bytes = static_cast<std::size_t>(file_bw) * file_bh *
                                    GDALGetDataTypeSizeBytes(band->GetRasterDataType());
    if ((decoded.size() + fresh) * block_bytes > options.file_cache_bytes) {
      band->FlushCache(false);
      decoded.clear();
    }
    decoded.insert(window.begin(), window.end());
  }

  const Block& blockAt(int col, int row) const {
    const int bs = options.block_size;
    const int bx = col / bs, by = row / bs;
    const long long key = static_cast<long long>(by) * ((cols + bs - 1) / bs) + bx;
    if (const auto hit = index.find(key); hit != index.end()) {
      lru.splice(lru.begin(), lru, hit->second);
      return hit->second->second;
    }
    Block b = freeBlock();
    b.x0 = bx * bs;
    b.y0 = by * bs;
    if (!readInto(b, bx, by)) {
      fail("read error at pixel (" + std::to_string(b.x0) + ", " + std::to_string(b.y0) +
           "): " + CPLGetLastErrorMsg());
    }
    ++stats.block_reads;
    lru.emplace_front(key, std::move(b));
    index[key] = lru.begin();
    return lru.front().second;
  }

  double node(int col, int row) const { return blockAt(col, row).at(col, row); }

  std::optional<double> bilinear(const Vec2& xy) const {
    // Pixel coordinates of the point relative to the node (pixel centre) grid.
    const double x = (xy.x() - gt[0]) / gt[1] - 0.5;
    const double y = (xy.y() - gt[3]) / gt[5] - 0.5;
    if (!(x >= 0.0 && y >= 0.0 && x <= cols - 1 && y <= rows - 1)) {
      ++stats.outside;
      return std::nullopt;
    }
    const int i = std::min(static_cast<int>(x), cols - 2);
    const int j = std::min(static_cast<int>(y), rows - 2);
    const double u = x - i, v = y - j;
    const double h00 = node(i, j), h10 = node(i + 1, j), h01 = node(i, j + 1),
                 h11 = node(i + 1, j + 1);
    if (isNodata(h00) || isNodata(h10) || isNodata(h01) || isNodata(h11)) {
      ++stats.nodata;
      return std::nullopt;
    }
    const double h = (1 - u) * (1 - v) * h00 + u * (1 - v) * h10 + (1 - u) * v * h01 + u * v * h11;
    return h * scale + offset;
  }
};

Terrain::Terrain(const std::string& path, const std::string& query_crs, TerrainOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->options = std::move(options);
  impl_->open();
  try {
    impl_->setupCrs(query_crs);
  } catch (const InputError& e) {
    if (e.source() == path) throw;
    throw InputError(path, "its CRS cannot be related to the route's: " + std::string(e.what()));
  }
}

Terrain::~Terrain() = default;
Terrain::Terrain(Terrain&&) noexcept = default;
Terrain& Terrain::operator=(Terrain&&) noexcept = default;

std::optional<double> Terrain::height(const Vec2& en) const {
  ++impl_->stats.queries;
  if (!impl_->to_raster) return impl_->bilinear(en);
  const auto xy = impl_->to_raster->forward(en);
  if (!xy) {
    ++impl_->stats.outside;
    return std::nullopt;
  }
  return impl_->bilinear(*xy);
}

const TerrainStats& Terrain::stats() const {
  return impl_->stats;
}
const std::string& Terrain::path() const {
  return impl_->path;
}
const std::string& Terrain::crsName() const {
  return impl_->crs_name;
}
bool Terrain::reprojects() const {
  return impl_->to_raster.has_value();
}
int Terrain::columns() const {
  return impl_->cols;
}
int Terrain::rows() const {
  return impl_->rows;
}
Vec2 Terrain::cellSize() const {
  return {std::fabs(impl_->gt[1]), std::fabs(impl_->gt[5])};
}

}  // namespace ommgps::geo
