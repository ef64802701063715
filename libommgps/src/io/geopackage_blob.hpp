#pragma once
// GeoPackage geometry blobs (GeoPackage 1.2, clause 2.1.3): the envelope of one, as the
// R-tree and the ST_ functions of its triggers need it, and points and line strings encoded
// byte for byte as GDAL 3.6 writes them: 'GP', version 0, a little-endian flags byte (no
// envelope for a point, XY for a line string, XYZ for a line string Z; 0x10 when empty), the
// srs_id, then ISO WKB (Z types 1001, 1002). An empty point is WKB NaN coordinates.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::io {

struct Envelope {
  double minx, maxx, miny, maxy;
};

// Copies n bytes, reversed unless `little_endian` is the host's order: it converts either way
// between the host's byte order and that one.
void copyOrdered(unsigned char* to, const void* v, std::size_t n, bool little_endian);

// The header's envelope when it has one, else the coordinates of a WKB point; nullopt for an
// empty geometry. Throws std::invalid_argument for what is not a GeoPackage blob or has no
// envelope and is not a point.
std::optional<Envelope> blobEnvelope(const unsigned char* data, int size);

// Encodes into `out` (its storage is reused). A point with a NaN x or y is GDAL's empty point;
// a line string without vertices is empty (and 2D, as OGR's is).
void encodePoint(std::vector<unsigned char>& out, std::int32_t srs_id, const Vec3& xyz, bool z);
void encodeLineString(std::vector<unsigned char>& out, std::int32_t srs_id,
                      const std::vector<Vec3>& xyz, bool z);

}  // namespace ommgps::io
