#pragma once
#include <cstdio>
#include <string>

namespace td {

// Streams a file to a temporary beside `path` and renames it over `path` only in commit(), so
// an interrupted or failed write never leaves a truncated file or replaces a good one. The
// destructor removes an uncommitted temporary.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  bool ok() const { return file_ != nullptr && !failed_; }
  // Appends bytes; after a failure further writes are ignored and commit() reports it.
  void write(const void* data, size_t size);
  void write(const std::string& s) { write(s.data(), s.size()); }
  // Flushes to disk and renames. False with `error` naming the file and the cause.
  bool commit(std::string& error);
  const std::string& path() const { return path_; }

 private:
  std::string path_, temp_;
  FILE* file_ = nullptr;
  bool failed_ = false;
  int errno_ = 0;
};

}  // namespace td
