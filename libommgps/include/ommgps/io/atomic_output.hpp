#pragma once
// Writing an output file so that an interrupted run leaves the previous file intact: the
// writer fills a temporary sibling (same folder, so the rename is atomic on POSIX) and
// commit() renames it over the final path. Without commit() the temporary is removed.

#include <filesystem>

namespace ommgps::io {

class AtomicOutput {
 public:
  // Creates the destination folder if needed; does not touch an existing final file.
  explicit AtomicOutput(std::filesystem::path final_path);
  ~AtomicOutput();  // removes the temporary (and SQLite sidecars) unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  // ".<name>.<pid>-<n>.tmp<ext>" beside the final file: write here. The extension is kept
  // so that drivers that go by it (GDAL) still recognise the format.
  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& finalPath() const { return final_; }

  // Renames the temporary into place. Throws std::filesystem::filesystem_error if the
  // temporary is missing or the rename fails (the previous final file is then unchanged).
  void commit();
  bool committed() const { return committed_; }

  // Removes the temporaries of final_path (and their SQLite sidecars) that a process killed
  // before commit or destruction left behind; returns how many. Call only when no writer of
  // that path is running (e.g. once a fleet's trips are all done).
  static int removeStrayTemporaries(const std::filesystem::path& final_path);

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace ommgps::io
