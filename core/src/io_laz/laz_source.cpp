#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "cropcloud/error.h"
#include "io_laz/laz_decoder.h"

namespace cc {

LazFileSource::LazFileSource(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throwInput(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    ::close(fd_);
    fd_ = -1;
    throwInput(path, "cannot read the file size");
  }
  size_ = uint64_t(st.st_size);
}

LazFileSource::~LazFileSource() {
  if (fd_ >= 0) ::close(fd_);
}

void LazFileSource::read(uint64_t offset, uint8_t* dst, size_t n) const {
  if (offset > size_ || n > size_ - offset)
    throwInput(path_, "LAZ data reaches past the end of the file (offset " + std::to_string(offset) + ", " +
                          std::to_string(n) + " bytes, file has " + std::to_string(size_) + ")",
               "the file is truncated");
  size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, dst + done, n - done, off_t(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) throwInput(path_, "read error in LAZ data");
    done += size_t(got);
  }
}

LazMemorySource::LazMemorySource(const uint8_t* data, size_t size, std::string name)
    : data_(data), size_(size), name_(std::move(name)) {}

void LazMemorySource::read(uint64_t offset, uint8_t* dst, size_t n) const {
  if (offset > size_ || n > size_ - offset)
    throwInput(name_, "LAZ data reaches past the end of the file (offset " + std::to_string(offset) + ", " +
                          std::to_string(n) + " bytes, file has " + std::to_string(size_) + ")",
               "the file is truncated");
  std::memcpy(dst, data_ + offset, n);
}

}  // namespace cc
