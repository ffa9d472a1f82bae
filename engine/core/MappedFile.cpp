#include "MappedFile.h"
#include "ErrorId.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace td {

std::shared_ptr<const MappedFile> MappedFile::open(const std::string& path, std::string& error,
                                                   bool prefault) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) {
    error = withErrorId(ErrorId::FileNotFound, path + ": cannot open: " + std::strerror(errno));
    return nullptr;
  }
  struct stat st{};
  if (fstat(fd, &st) != 0) {
    error = withErrorId(ErrorId::FileRead, path + ": cannot read: " + std::strerror(errno));
    ::close(fd);
    return nullptr;
  }
  // A device or pipe (/dev/zero) has no size to map and might never end: refused too.
  if (!S_ISREG(st.st_mode)) {
    error = withErrorId(ErrorId::FileNotRegular, path + ": cannot read: " +
            (S_ISDIR(st.st_mode) ? "it is a directory" : "not a regular file (a device or a pipe)"));
    ::close(fd);
    return nullptr;
  }
  std::shared_ptr<MappedFile> f(new MappedFile());
  f->path_ = path;
  f->size_ = size_t(st.st_size);
  if (f->size_ == 0) {
    ::close(fd);
    static const uint8_t kEmpty[1] = {0};
    f->data_ = kEmpty;
    return f;
  }
#ifdef MAP_POPULATE
  const int flags = MAP_PRIVATE | (prefault ? MAP_POPULATE : 0);
#else
  const int flags = MAP_PRIVATE;
  (void)prefault;
#endif
  void* p = mmap(nullptr, f->size_, PROT_READ, flags, fd, 0);
  if (p != MAP_FAILED) {
    f->data_ = static_cast<const uint8_t*>(p);
    f->mapped_ = true;
    ::close(fd);
    return f;
  }
  // No mmap (some virtual file systems): one read into one allocation.
  uint8_t* buffer = static_cast<uint8_t*>(std::malloc(f->size_));
  if (!buffer) {
    error = withErrorId(ErrorId::OutOfMemory, path + ": not enough memory to read " + std::to_string(f->size_) + " bytes");
    ::close(fd);
    return nullptr;
  }
  size_t done = 0;
  while (done < f->size_) {
    const ssize_t n = ::read(fd, buffer + done, f->size_ - done);
    if (n <= 0) {
      error = withErrorId(ErrorId::FileRead, path + ": read failed after " + std::to_string(done) + " bytes: " +
              (n == 0 ? "the file shrank while reading" : std::strerror(errno)));
      std::free(buffer);
      ::close(fd);
      return nullptr;
    }
    done += size_t(n);
  }
  ::close(fd);
  f->data_ = buffer;
  return f;
}

void MappedFile::releaseBefore(size_t offset) const {
  if (!mapped_) return;
  const size_t page = size_t(sysconf(_SC_PAGESIZE));
  const size_t bytes = std::min(offset, size_) / page * page;
  if (bytes) madvise(const_cast<uint8_t*>(data_), bytes, MADV_DONTNEED);
}

MappedFile::~MappedFile() {
  if (size_ == 0) return;
  if (mapped_)
    munmap(const_cast<uint8_t*>(data_), size_);
  else
    std::free(const_cast<uint8_t*>(data_));
}

}  // namespace td
