#include "ommgps/gnss/line_source.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "ommgps/core/input_error.hpp"

namespace ommgps::gnss {

bool LineSource::next(std::string& line) {
  if (has_pushed_back_) {
    has_pushed_back_ = false;
    line.swap(pushed_back_);
    return true;
  }
  return readLine(line);
}

void LineSource::unread(std::string line) {
  pushed_back_ = std::move(line);
  has_pushed_back_ = true;
}

namespace {

// zlib reads gzip, not the LZW of Unix compress (.Z, still common for old CRX archives):
// say so rather than report its bytes as a malformed first line.
void rejectUnixCompress(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return;  // gzopen reports it
  unsigned char magic[2] = {0, 0};
  const size_t n = std::fread(magic, 1, 2, f);
  std::fclose(f);
  if (n == 2 && magic[0] == 0x1f && magic[1] == 0x9d)
    throw InputError(path,
                     "Unix compress (.Z) data: expected plain or gzip text (uncompress it first)");
}

// zlib reads gzip members and, transparently, plain files: one class serves both.
class GzipFileLineSource final : public LineSource {
 public:
  explicit GzipFileLineSource(const std::string& path) : path_(path) {
    rejectUnixCompress(path);
    file_ = gzopen(path.c_str(), "rb");
    if (file_ == nullptr) throw InputError(path, "cannot open the file for reading");
    gzbuffer(file_, 1 << 17);
    std::error_code unknown;  // a size that cannot be read only leaves the share at 0
    const auto size = std::filesystem::file_size(path, unknown);
    size_ = unknown ? 0.0 : static_cast<double>(size);
  }
  ~GzipFileLineSource() override { gzclose(file_); }
  GzipFileLineSource(const GzipFileLineSource&) = delete;
  GzipFileLineSource& operator=(const GzipFileLineSource&) = delete;

  const std::string& name() const override { return path_; }
  long lineNumber() const override { return line_number_; }
  double fractionRead() const override {
    return size_ > 0.0 ? std::min(1.0, static_cast<double>(gzoffset(file_)) / size_) : 0.0;
  }

 protected:
  bool readLine(std::string& line) override {
    line.clear();
    char buf[512];
    bool got_any = false;
    while (gzgets(file_, buf, sizeof buf) != nullptr) {
      got_any = true;
      const size_t n = std::strlen(buf);
      if (n > 0 && buf[n - 1] == '\n') {
        line.append(buf, n - 1);
        break;
      }
      line.append(buf, n);
    }
    if (!got_any) {
      checkStreamError();
      return false;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_number_;
    return true;
  }

 private:
  void checkStreamError() const {
    int code = Z_OK;
    const char* message = gzerror(file_, &code);
    if (code != Z_OK && code != Z_STREAM_END)
      throw InputError(path_, line_number_ + 1,
                       std::string("unreadable compressed data: ") + message);
  }

  std::string path_;
  gzFile file_ = nullptr;
  long line_number_ = 0;
  double size_ = 0.0;  // bytes of the file
};

}  // namespace

std::unique_ptr<LineSource> openTextLines(const std::string& path) {
  return std::make_unique<GzipFileLineSource>(path);
}

}  // namespace ommgps::gnss
