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

namespace {

// What a path that is not a regular file is, for the message: the real cause, not a stale errno.
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (a named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::shared_ptr<const MappedFile> MappedFile::open(const std::string& path, std::string& error,
                                                   bool prefault, InputLimitField sizeLimit) {
  // stat before open: opening a FIFO for reading blocks until a writer comes, and a device
  // (/dev/zero) never ends. Neither is opened at all.
  struct stat before{};
  if (::stat(path.c_str(), &before) != 0) {
    const int cause = errno;
    error = withErrorId(ErrorId::FileNotFound, path + ": cannot open: " + std::strerror(cause));
    return nullptr;
  }
  const auto notRegular = [&](mode_t mode) {
    error = withErrorId(ErrorId::FileNotRegular,
                        path + ": cannot read: it is " + kindOf(mode) + ", not a regular file");
    return nullptr;
  };
  if (!S_ISREG(before.st_mode)) return notRegular(before.st_mode);
  // O_NONBLOCK as well: if the path became a FIFO since the stat, open still returns at once
  // (and fstat below refuses it); on a regular file the flag changes nothing.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int cause = errno;
    error = withErrorId(ErrorId::FileNotFound, path + ": cannot open: " + std::strerror(cause));
    return nullptr;
  }
  struct stat st{};
  if (fstat(fd, &st) != 0) {
    const int cause = errno;
    error = withErrorId(ErrorId::FileRead, path + ": cannot read: " + std::strerror(cause));
    ::close(fd);
    return nullptr;
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return notRegular(st.st_mode);
  }
  if (sizeLimit) {
    const InputLimitInfo& limit = inputLimitInfo(sizeLimit);
    const int64_t most = inputLimits().*sizeLimit;
    if (st.st_size > most) {
      error = withErrorId(limit.id, path + ": " + std::to_string(st.st_size) + " bytes is " +
                                        overLimit(sizeLimit, most));
      ::close(fd);
      return nullptr;
    }
  }
  std::shared_ptr<MappedFile> f(new MappedFile());
  f->path_ = path;
  f->size_ = size_t(st.st_size);
  const auto changed = [&](const std::string& how) {
    error = withErrorId(ErrorId::FileChanged, path + ": " + how + " while it was read (" +
                                                  std::to_string(f->size_) + " bytes when opened)");
    ::close(fd);
    return nullptr;
  };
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
    // The mapping covers the size at open; a file that grew or shrank meanwhile is not the
    // file that was measured (the destructor unmaps what was mapped).
    struct stat after{};
    if (fstat(fd, &after) == 0 && after.st_size != st.st_size)
      return changed(after.st_size > st.st_size ? "it grew" : "it shrank");
    ::close(fd);
    return f;
  }
  // No mmap (some virtual file systems): one read into one allocation, of the size stated at
  // open and not a byte more.
  uint8_t* buffer = static_cast<uint8_t*>(std::malloc(f->size_));
  if (!buffer) {
    error = withErrorId(ErrorId::OutOfMemory, path + ": not enough memory to read " + std::to_string(f->size_) + " bytes");
    ::close(fd);
    return nullptr;
  }
  f->data_ = buffer;  // freed by the destructor from here on
  const bool read = readStatedSize(fd, buffer, f->size_, path, error);
  ::close(fd);
  if (!read) return nullptr;
  return f;
}

bool readStatedSize(int fd, uint8_t* buffer, size_t size, const std::string& path,
                    std::string& error) {
  const auto changed = [&](const char* how) {
    error = withErrorId(ErrorId::FileChanged, path + ": " + how + " while it was read (" +
                                                  std::to_string(size) + " bytes when opened)");
    return false;
  };
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, buffer + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int cause = errno;
      error = withErrorId(ErrorId::FileRead, path + ": read failed after " + std::to_string(done) +
                                                 " bytes: " + std::strerror(cause));
      return false;
    }
    if (n == 0) return changed("it shrank");
    done += size_t(n);
  }
  uint8_t extra = 0;
  ssize_t more;
  do more = ::read(fd, &extra, 1);
  while (more < 0 && errno == EINTR);
  if (more > 0) return changed("it grew");
  return true;
}

bool readTextFile(const std::string& path, std::string& out, std::string& error,
                  InputLimitField sizeLimit) {
  const std::shared_ptr<const MappedFile> file = MappedFile::open(path, error, false, sizeLimit);
  if (!file) return false;
  out.assign(reinterpret_cast<const char*>(file->data()), file->size());
  return true;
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
