#include "AtomicFile.h"
#include "ErrorId.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace td {

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  // The pid keeps two writers of the same file (two processes converting at once) apart.
  temp_ = path_ + ".tmp-" + std::to_string(getpid());
  file_ = std::fopen(temp_.c_str(), "wb");
  if (!file_) errno_ = errno;
}

AtomicFileWriter::~AtomicFileWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(temp_.c_str());
  }
}

void AtomicFileWriter::write(const void* data, size_t size) {
  if (!ok() || size == 0) return;
  if (std::fwrite(data, 1, size, file_) != size) {
    failed_ = true;
    errno_ = errno;
  }
}

bool AtomicFileWriter::commit(std::string& error) {
  if (!file_) {
    error = withErrorId(ErrorId::FileWrite, "cannot write '" + path_ + "': " + std::strerror(errno_ ? errno_ : EIO));
    return false;
  }
  bool good = !failed_ && std::fflush(file_) == 0;
  if (good && fsync(fileno(file_)) != 0) good = false;
  if (!good && !errno_) errno_ = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!good || !closed) {
    std::remove(temp_.c_str());
    error = withErrorId(ErrorId::FileWrite, "cannot write '" + path_ + "': " +
                                                std::strerror(errno_ ? errno_ : EIO) +
                                                " (the previous file, if any, is unchanged)");
    return false;
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    error = withErrorId(ErrorId::FileWrite, "cannot replace '" + path_ + "': " + std::strerror(errno));
    std::remove(temp_.c_str());
    return false;
  }
  return true;
}

}  // namespace td
