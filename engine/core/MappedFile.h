#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "InputLimits.h"

namespace td {

// A whole file, read-only, in memory: mapped where the platform can (no copy; pages come
// from the page cache), else read into one allocation. Immutable once opened, so it can be
// shared (PackedMesh keeps the cache file's mapping alive while its shapes point into it).
class MappedFile {
 public:
  // Opens `path`: the one way the engine reads a file it is given. Null with `error` naming
  // the file and the cause. Only regular files: a directory, FIFO, device or socket is refused
  // by what it is, before it is opened (so a FIFO never blocks and /dev/zero is never read).
  // `sizeLimit`, when given, names the InputLimits field the file's size is checked against
  // before a byte is mapped. A file that grows or shrinks while it is read is refused too.
  // `prefault` asks the kernel to map every page up front (one bulk step instead of a fault
  // per 4 KiB page).
  static std::shared_ptr<const MappedFile> open(const std::string& path, std::string& error,
                                                bool prefault = true,
                                                InputLimitField sizeLimit = nullptr);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const uint8_t* data() const { return data_; }
  // Tells the kernel the bytes before `offset` are not needed for now (a reader that goes
  // front to back): their pages leave this process; touching them again reads them back.
  void releaseBefore(size_t offset) const;
  size_t size() const { return size_; }
  bool mapped() const { return mapped_; }
  const std::string& path() const { return path_; }

 private:
  MappedFile() = default;
  std::string path_;
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;
};

// The whole file as text, read through MappedFile::open (the same checks and `sizeLimit`).
// False with `error` naming the file and the cause.
bool readTextFile(const std::string& path, std::string& out, std::string& error,
                  InputLimitField sizeLimit = nullptr);

// The read MappedFile falls back to where a file cannot be mapped: exactly `size` bytes from
// `fd` into `buffer`, and not a byte more. False with `error` (id file.changed) when the file
// ends early or has more to give (it grew since it was measured), or file.read.
bool readStatedSize(int fd, uint8_t* buffer, size_t size, const std::string& path,
                    std::string& error);

}  // namespace td
