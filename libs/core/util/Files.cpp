#include "core/util/Files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace oe {

Result<std::vector<uint8_t>> readFileBytes(const std::string& path, uint64_t maxBytes) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{"cannot open '" + path + "': " + std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error{"'" + path + "' is not a regular file"};
  }
  if (uint64_t(st.st_size) > maxBytes) {
    ::close(fd);
    return Error{"'" + path + "' is too large (" + std::to_string(st.st_size) + " bytes)"};
  }
  std::vector<uint8_t> bytes(size_t(st.st_size));
  size_t got = 0;
  while (got < bytes.size()) {
    ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      return Error{"cannot read '" + path +
                   "': " + (n < 0 ? std::strerror(errno) : "unexpected end of file")};
    }
    got += size_t(n);
  }
  ::close(fd);
  return bytes;
}

Status writeFileAtomic(const std::string& path, const void* data, size_t size) {
  std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Error{"cannot write '" + path + "': " + std::strerror(errno)};
  const auto* p = static_cast<const uint8_t*>(data);
  size_t done = 0;
  while (done < size) {
    ssize_t n = ::write(fd, p + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return Error{"cannot write '" + path + "': " + why};
    }
    done += size_t(n);
  }
  int synced = ::fsync(fd);
  int syncErr = errno;
  int closed = ::close(fd);
  if (synced != 0 || closed != 0) {
    std::string why = std::strerror(synced != 0 ? syncErr : errno);
    ::unlink(tmp.c_str());
    return Error{"cannot write '" + path + "': " + why};
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return Error{"cannot write '" + path + "': " + why};
  }
  syncParentDirectory(path);
  return {};
}

void syncParentDirectory(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace oe
