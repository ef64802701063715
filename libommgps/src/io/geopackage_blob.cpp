#include "geopackage_blob.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace ommgps::io {
namespace {

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// Reads little- or big-endian numbers of a geometry blob, bounds-checked.
class BlobReader {
 public:
  BlobReader(const unsigned char* data, int size) : p_(data), n_(size < 0 ? 0 : size) {}
  template <typename T>
  T at(std::size_t offset, bool little_endian) const {
    if (offset + sizeof(T) > n_) throw std::invalid_argument("geometry blob too short");
    T v;
    copyOrdered(reinterpret_cast<unsigned char*>(&v), p_ + offset, sizeof(T), little_endian);
    return v;
  }
  unsigned char byte(std::size_t offset) const { return at<unsigned char>(offset, true); }

 private:
  const unsigned char* p_;
  std::size_t n_;
};

constexpr std::uint8_t kLittleEndian = 0x01;
constexpr std::uint8_t kEnvelopeXY = 1 << 1;
constexpr std::uint8_t kEnvelopeXYZ = 2 << 1;
constexpr std::uint8_t kEmpty = 0x10;

template <typename T>
void put(std::vector<unsigned char>& out, T v) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  copyOrdered(out.data() + at, &v, sizeof(T), true);
}

void putHeader(std::vector<unsigned char>& out, std::uint8_t flags, std::int32_t srs_id) {
  out.clear();
  out.push_back('G');
  out.push_back('P');
  out.push_back(0);  // version 0: GeoPackage 1.x
  out.push_back(flags);
  put(out, srs_id);
}

}  // namespace

void copyOrdered(unsigned char* to, const void* v, std::size_t n, bool little_endian) {
  std::memcpy(to, v, n);
  if (little_endian != hostIsLittleEndian()) std::reverse(to, to + n);
}

std::optional<Envelope> blobEnvelope(const unsigned char* data, int size) {
  const BlobReader blob(data, size);
  if (blob.byte(0) != 'G' || blob.byte(1) != 'P') throw std::invalid_argument("not GeoPackage");
  const unsigned flags = blob.byte(3);
  if (flags & kEmpty) return std::nullopt;
  const bool header_le = flags & kLittleEndian;
  const unsigned envelope = (flags >> 1) & 7u;
  if (envelope > 4) throw std::invalid_argument("bad envelope indicator");
  if (envelope > 0) {  // minx, maxx, miny, maxy first
    return Envelope{blob.at<double>(8, header_le), blob.at<double>(16, header_le),
                    blob.at<double>(24, header_le), blob.at<double>(32, header_le)};
  }
  constexpr std::size_t wkb = 8;  // no envelope: the WKB follows the 8-byte header
  const bool wkb_le = blob.byte(wkb) == 1;
  const std::uint32_t type = blob.at<std::uint32_t>(wkb + 1, wkb_le);
  const bool point = type % 1000 == 1 || (type & 0x0fffffffu) == 1;  // ISO or extended WKB
  if (!point) throw std::invalid_argument("not a point and no envelope in the header");
  const double x = blob.at<double>(wkb + 5, wkb_le), y = blob.at<double>(wkb + 13, wkb_le);
  if (std::isnan(x) || std::isnan(y)) return std::nullopt;  // WKB's empty point
  return Envelope{x, x, y, y};
}

void encodePoint(std::vector<unsigned char>& out, std::int32_t srs_id, const Vec3& p, bool z) {
  const bool empty = std::isnan(p.x()) || std::isnan(p.y());
  putHeader(out, kLittleEndian | (empty ? kEmpty : 0), srs_id);
  out.push_back(1);  // WKB little-endian
  put<std::uint32_t>(out, z ? 1001 : 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  put(out, empty ? nan : p.x());
  put(out, empty ? nan : p.y());
  if (z) put(out, empty ? nan : p.z());
}

void encodeLineString(std::vector<unsigned char>& out, std::int32_t srs_id,
                      const std::vector<Vec3>& xyz, bool z) {
  z = z && !xyz.empty();  // OGR's empty line string has no Z: it has never had a vertex
  if (xyz.empty()) {
    putHeader(out, kLittleEndian | kEmpty, srs_id);
  } else {
    putHeader(out, kLittleEndian | (z ? kEnvelopeXYZ : kEnvelopeXY), srs_id);
    Vec3 lo = xyz.front(), hi = xyz.front();
    for (const auto& p : xyz) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    put(out, lo.x());
    put(out, hi.x());
    put(out, lo.y());
    put(out, hi.y());
    if (z) {
      put(out, lo.z());
      put(out, hi.z());
    }
  }
  out.push_back(1);
  put<std::uint32_t>(out, z ? 1002 : 2);
  put(out, static_cast<std::uint32_t>(xyz.size()));
  for (const auto& p : xyz) {
    put(out, p.x());
    put(out, p.y());
    if (z) put(out, p.z());
  }
}

}  // namespace ommgps::io
