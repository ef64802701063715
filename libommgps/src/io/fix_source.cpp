#include "ommgps/io/fix_source.hpp"

#include <filesystem>

#include "ommgps/io/fix_csv_reader.hpp"
#include "ommgps/io/fix_layer_reader.hpp"
#include "ommgps/io/nmea_reader.hpp"

namespace ommgps::io {
namespace {

template <class Reader>
class ReaderSource : public FixSource {
 public:
  template <class... Args>
  explicit ReaderSource(Args&&... args) : reader_(std::forward<Args>(args)...) {}
  bool next(gnss::PositionFix& out) override { return reader_.next(out); }
  const DefectTally& defects() const override { return reader_.defects(); }

 private:
  Reader reader_;
};

}  // namespace

std::unique_ptr<FixSource> openFixSource(const std::string& path, const std::string& time_field) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".nmea" || ext == ".log" || ext == ".txt") {
    return std::make_unique<ReaderSource<NmeaReader>>(path);
  }
  if (ext == ".csv") return std::make_unique<ReaderSource<FixCsvReader>>(path);
  return std::make_unique<ReaderSource<FixLayerReader>>(path, time_field);
}

}  // namespace ommgps::io
