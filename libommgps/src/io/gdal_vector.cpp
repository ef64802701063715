#include "gdal_vector.hpp"

#include <mutex>

namespace ommgps::io::detail {

DatasetPtr openVector(const std::string& path, const std::vector<std::string>& drivers) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  std::vector<const char*> names;
  for (const auto& d : drivers) names.push_back(d.c_str());
  names.push_back(nullptr);
  CPLErrorReset();
  return DatasetPtr(GDALDataset::FromHandle(
      GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                 drivers.empty() ? nullptr : names.data(), nullptr, nullptr)));
}

}  // namespace ommgps::io::detail
