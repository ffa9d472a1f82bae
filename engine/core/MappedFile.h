#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace td {

// A whole file, read-only, in memory: mapped where the platform can (no copy; pages come
// from the page cache), else read into one allocation. Immutable once opened, so it can be
// shared (PackedMesh keeps the cache file's mapping alive while its shapes point into it).
class MappedFile {
 public:
  // Opens `path`. False with `error` naming the file and the cause. `prefault` asks the
  // kernel to map every page up front (one bulk step instead of a fault per 4 KiB page).
  static std::shared_ptr<const MappedFile> open(const std::string& path, std::string& error,
                                                bool prefault = true);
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

}  // namespace td
