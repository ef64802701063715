#include "ommgps/io/geopackage_rtree.hpp"

#include "geopackage_blob.hpp"
#include "sqlite_database.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ommgps::io {
namespace {

// SQLite's R-tree of 2 dimensions: a cell is a 64-bit id and minx, maxx, miny, maxy as
// 32-bit floats, all big-endian; a node is a 2-byte depth (root only), a 2-byte cell count
// and its cells, padded to the node size the table was created with.
constexpr int kCellBytes = 8 + 4 * 4;
constexpr int kNodeHeaderBytes = 4;

struct Box {
  float minx, maxx, miny, maxy;
  double cx() const { return 0.5 * (double(minx) + maxx); }
  double cy() const { return 0.5 * (double(miny) + maxy); }
};

struct Cell {
  std::int64_t id;  // a feature's fid in a leaf, a child's node number above
  Box box;
};

struct Node {
  std::int64_t number;
  std::vector<Cell> cells;
};

// Bounds are rounded outwards to floats so the stored box still holds the point, as SQLite
// does when it stores a REAL bound.
float roundedDown(double v) {
  if (v > FLT_MAX) return FLT_MAX;
  if (v < -FLT_MAX) return -INFINITY;
  const float f = static_cast<float>(v);
  return f > v ? std::nextafter(f, -INFINITY) : f;
}
float roundedUp(double v) {
  if (v > FLT_MAX) return INFINITY;
  if (v < -FLT_MAX) return -FLT_MAX;
  const float f = static_cast<float>(v);
  return f < v ? std::nextafter(f, INFINITY) : f;
}

Box unionOf(const std::vector<Cell>& cells) {
  Box b = cells.front().box;
  for (const auto& c : cells) {
    b = {std::min(b.minx, c.box.minx), std::max(b.maxx, c.box.maxx), std::min(b.miny, c.box.miny),
         std::max(b.maxy, c.box.maxy)};
  }
  return b;
}

// A geometry's envelope rounded outwards to floats; nullopt: an empty geometry.
std::optional<Box> boxOf(const unsigned char* data, int size) {
  const auto e = blobEnvelope(data, size);
  if (!e) return std::nullopt;
  return Box{roundedDown(e->minx), roundedUp(e->maxx), roundedDown(e->miny), roundedUp(e->maxy)};
}

std::vector<Cell> readCells(Database& db, const RtreeTable& t) {
  Statement select(db, "SELECT " + quotedIdentifier(t.fid_column) + ", " +
                           quotedIdentifier(t.geometry_column) + " FROM " +
                           quotedIdentifier(t.table) + " WHERE " +
                           quotedIdentifier(t.geometry_column) + " IS NOT NULL");
  std::vector<Cell> cells;
  while (select.step()) {
    const std::int64_t fid = sqlite3_column_int64(select.handle(), 0);
    const auto* data = static_cast<const unsigned char*>(sqlite3_column_blob(select.handle(), 1));
    try {
      if (const auto box = boxOf(data, sqlite3_column_bytes(select.handle(), 1))) {
        cells.push_back({fid, *box});
      }
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(db.path() + ": table '" + t.table + "', feature " +
                               std::to_string(fid) + ": cannot index its geometry: " + e.what());
    }
  }
  return cells;
}

// One level of Sort-Tile-Recursive packing: full nodes of nearby cells, in vertical slices.
std::vector<Node> pack(std::vector<Cell> cells, std::size_t fanout) {
  const std::size_t nodes = (cells.size() + fanout - 1) / fanout;
  const auto slices = static_cast<std::size_t>(std::ceil(std::sqrt(double(nodes))));
  const std::size_t per_slice = fanout * ((nodes + slices - 1) / slices);
  std::sort(cells.begin(), cells.end(),
            [](const Cell& a, const Cell& b) { return a.box.cx() < b.box.cx(); });
  std::vector<Node> level;
  for (std::size_t s = 0; s < cells.size(); s += per_slice) {
    const auto end = cells.begin() + std::min(cells.size(), s + per_slice);
    std::sort(cells.begin() + s, end,
              [](const Cell& a, const Cell& b) { return a.box.cy() < b.box.cy(); });
    for (auto c = cells.begin() + s; c < end; c += std::min<std::ptrdiff_t>(fanout, end - c)) {
      level.push_back({0, std::vector<Cell>(c, c + std::min<std::ptrdiff_t>(fanout, end - c))});
    }
  }
  return level;
}

// Levels from the leaves up; the last holds the root, node 1. Others are numbered from 2.
std::vector<std::vector<Node>> packTree(std::vector<Cell> leaves, std::size_t fanout) {
  std::vector<std::vector<Node>> levels{pack(std::move(leaves), fanout)};
  std::int64_t next = 2;
  while (levels.back().size() > 1) {
    std::vector<Cell> parents;
    for (auto& n : levels.back()) {
      n.number = next++;
      parents.push_back({n.number, unionOf(n.cells)});
    }
    levels.push_back(pack(std::move(parents), fanout));
  }
  levels.back().front().number = 1;
  return levels;
}

std::vector<unsigned char> nodeBlob(const Node& n, std::uint16_t depth, std::size_t size) {
  std::vector<unsigned char> blob(size, 0);
  const auto count = static_cast<std::uint16_t>(n.cells.size());
  copyOrdered(blob.data(), &depth, 2, false);
  copyOrdered(blob.data() + 2, &count, 2, false);
  std::size_t at = kNodeHeaderBytes;
  for (const auto& c : n.cells) {
    copyOrdered(blob.data() + at, &c.id, 8, false);
    const float bounds[4] = {c.box.minx, c.box.maxx, c.box.miny, c.box.maxy};
    for (int k = 0; k < 4; ++k) copyOrdered(blob.data() + at + 8 + 4 * k, &bounds[k], 4, false);
    at += kCellBytes;
  }
  return blob;
}

void writeTree(Database& db, const std::string& rtree, const std::vector<std::vector<Node>>& levels,
               std::size_t node_size) {
  Statement node(db,
                 "INSERT OR REPLACE INTO " + quotedIdentifier(rtree + "_node") + " VALUES (?, ?)");
  Statement parent(db, "INSERT INTO " + quotedIdentifier(rtree + "_parent") + " VALUES (?, ?)");
  Statement rowid(db, "INSERT INTO " + quotedIdentifier(rtree + "_rowid") + " VALUES (?, ?)");
  const auto depth = static_cast<std::uint16_t>(levels.size() - 1);
  std::vector<std::pair<std::int64_t, std::int64_t>> leaf_of;  // (fid, its leaf's node)
  for (std::size_t l = 0; l < levels.size(); ++l) {
    for (const auto& n : levels[l]) {
      node.bind(1, n.number);
      node.bind(2, nodeBlob(n, n.number == 1 ? depth : 0, node_size));
      node.run();
      for (const auto& c : n.cells) {
        if (l == 0) {
          leaf_of.emplace_back(c.id, n.number);
          continue;
        }
        parent.bind(1, c.id);
        parent.bind(2, n.number);
        parent.run();
      }
    }
  }
  // In fid order, each row goes to the end of the _rowid B-tree: in the leaves' spatial
  // order every insert was a search and a page split somewhere in the middle.
  std::sort(leaf_of.begin(), leaf_of.end());
  for (const auto& [fid, leaf] : leaf_of) {
    rowid.bind(1, fid);
    rowid.bind(2, leaf);
    rowid.run();
  }
}

// The extension's triggers (GeoPackage 1.2, annex F.3), as GDAL writes them, so that later
// edits of the table keep the index current.
void addTriggers(Database& db, const RtreeTable& t, const std::string& rtree) {
  const std::string tb = quotedIdentifier(t.table), r = quotedIdentifier(rtree),
                    i = quotedIdentifier(t.fid_column), g = quotedIdentifier(t.geometry_column);
  const std::string name = rtree + "_";
  const std::string values = " VALUES (NEW." + i + ",ST_MinX(NEW." + g + "), ST_MaxX(NEW." + g +
                             "),ST_MinY(NEW." + g + "), ST_MaxY(NEW." + g + "))";
  const std::string upsert = "INSERT OR REPLACE INTO " + r + values + "; END";
  const std::string has_geometry = "(NEW." + g + " NOTNULL AND NOT ST_IsEmpty(NEW." + g + "))";
  const std::string no_geometry = "(NEW." + g + " ISNULL OR ST_IsEmpty(NEW." + g + "))";
  const std::string same_id = " WHEN OLD." + i + " = NEW." + i + " AND ";
  const std::string new_id = " WHEN OLD." + i + " != NEW." + i + " AND ";
  const std::string delete_old = "DELETE FROM " + r + " WHERE id = OLD." + i + "; ";
  const std::string trigger = "CREATE TRIGGER ";
  db.exec(trigger + quotedIdentifier(name + "insert") + " AFTER INSERT ON " + tb + " WHEN (new." +
          g + " NOT NULL AND NOT ST_IsEmpty(NEW." + g + ")) BEGIN " + upsert);
  db.exec(trigger + quotedIdentifier(name + "update1") + " AFTER UPDATE OF " + g + " ON " + tb +
          same_id + has_geometry + " BEGIN " + upsert);
  db.exec(trigger + quotedIdentifier(name + "update2") + " AFTER UPDATE OF " + g + " ON " + tb +
          same_id + no_geometry + " BEGIN " + delete_old + "END");
  db.exec(trigger + quotedIdentifier(name + "update3") + " AFTER UPDATE ON " + tb + new_id +
          has_geometry + " BEGIN " + delete_old + upsert);
  db.exec(trigger + quotedIdentifier(name + "update4") + " AFTER UPDATE ON " + tb + new_id +
          no_geometry + " BEGIN DELETE FROM " + r + " WHERE id IN (OLD." + i + ", NEW." + i +
          "); END");
  db.exec(trigger + quotedIdentifier(name + "delete") + " AFTER DELETE ON " + tb + " WHEN old." +
          g + " NOT NULL BEGIN " + delete_old + "END");
}

void registerExtension(Database& db, const RtreeTable& t) {
  db.exec(
      "CREATE TABLE IF NOT EXISTS gpkg_extensions (table_name TEXT,column_name TEXT,"
      "extension_name TEXT NOT NULL,definition TEXT NOT NULL,scope TEXT NOT NULL,"
      "CONSTRAINT ge_tce UNIQUE (table_name, column_name, extension_name))");
  Statement insert(db,
                   "INSERT INTO gpkg_extensions VALUES (?, ?, 'gpkg_rtree_index', "
                   "'http://www.geopackage.org/spec120/#extension_rtree', 'write-only')");
  sqlite3_bind_text(insert.handle(), 1, t.table.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert.handle(), 2, t.geometry_column.c_str(), -1, SQLITE_TRANSIENT);
  insert.run();
}

std::size_t rootNodeSize(Database& db, const std::string& rtree) {
  Statement size(
      db, "SELECT length(data) FROM " + quotedIdentifier(rtree + "_node") + " WHERE nodeno = 1");
  if (!size.step()) db.fail("the new R-tree has no root node");
  return static_cast<std::size_t>(sqlite3_column_int64(size.handle(), 0));
}

}  // namespace

void buildPackedRtrees(const std::string& path, const std::vector<RtreeTable>& tables) {
  if (tables.empty()) return;
  Database db(path, "spatial index");
  db.exec("BEGIN");  // one transaction for all of them: one journal and sync, not one a table
  for (const RtreeTable& t : tables) {
    const std::string rtree = "rtree_" + t.table + "_" + t.geometry_column;
    db.exec("CREATE VIRTUAL TABLE " + quotedIdentifier(rtree) +
            " USING rtree(id, minx, maxx, miny, maxy)");
    std::vector<Cell> cells = readCells(db, t);
    if (!cells.empty()) {
      const std::size_t node_size = rootNodeSize(db, rtree);  // SQLite's choice for the page size
      const std::size_t fanout = (node_size - kNodeHeaderBytes) / kCellBytes;
      writeTree(db, rtree, packTree(std::move(cells), fanout), node_size);
    }
    addTriggers(db, t, rtree);
    registerExtension(db, t);
  }
  db.exec("COMMIT");
}

}  // namespace ommgps::io
