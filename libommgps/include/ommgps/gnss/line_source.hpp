#pragma once
// Text lines read one at a time, so that a 24 h 1 Hz observation file is never held in
// memory whole. Plain and gzip files are both opened with openTextLines (zlib detects the
// gzip magic bytes and inflates in place); Compact RINEX is a filter on top
// (hatanaka_line_source.hpp).

#include <memory>
#include <string>

namespace ommgps::gnss {

class LineSource {
 public:
  virtual ~LineSource() = default;

  // The next line without its end-of-line characters ("\n" or "\r\n"); false at the end.
  bool next(std::string& line);
  // Hands a line back: the following next() returns it again (one line of look-ahead).
  void unread(std::string line);

  // The name used in error messages (the file path).
  virtual const std::string& name() const = 0;
  // 1-based number, in the underlying file, of the last line consumed; 0 before the first.
  virtual long lineNumber() const = 0;
  // Share of the file's bytes consumed so far, 0 to 1, for progress bars: a compressed file
  // counts its compressed bytes, so the share follows the file, not its lines.
  virtual double fractionRead() const = 0;

 protected:
  virtual bool readLine(std::string& line) = 0;

 private:
  std::string pushed_back_;
  bool has_pushed_back_ = false;
};

// Opens a plain or gzip-compressed text file. Throws InputError if it cannot be opened.
std::unique_ptr<LineSource> openTextLines(const std::string& path);

}  // namespace ommgps::gnss
