#pragma once
// Private to io: opening vector data sets through GDAL/OGR with an owning handle.

#include <gdal_priv.h>

#include <memory>
#include <string>
#include <vector>

namespace ommgps::io::detail {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

// nullptr where GDAL cannot open it; drivers restricts the drivers tried (empty: all).
DatasetPtr openVector(const std::string& path, const std::vector<std::string>& drivers = {});

}  // namespace ommgps::io::detail
