#include "util/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "util/errors.hpp"
#include "util/files.hpp"

namespace uavvlc {

namespace {

// The pid written in a lock file ("?" when it cannot be read).
std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "?" : s;
}

// True when `fd` is still the file at `path` (a finishing holder unlinks it before unlocking).
bool still_linked(int fd, const std::string& path) {
  struct stat a {}, b {};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

OutputLock::OutputLock(const std::string& out, const std::string& flag) : path_(output_target(out, flag) + ".lock") {
  for (int attempt = 0; attempt < 10; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(flag + " " + out + ": cannot create the lock " + path_ + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const std::string pid = holder_of(fd_);
      ::close(fd_);
      fd_ = -1;
      throw InputError(flag + " " + out + ": another bench_all (pid " + pid + ") is writing it (lock " + path_ +
                       "); wait for it to finish or choose another " + flag);
    }
    if (still_linked(fd_, path_)) break;
    ::close(fd_);  // locked a file its holder had just removed: take the new one
    fd_ = -1;
  }
  if (fd_ < 0) throw InputError(flag + " " + out + ": cannot take the lock " + path_);
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool wrote = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) >= 0;
  (void)wrote;  // without the pid the lock still holds; a second writer's message shows "?"
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // before unlocking, so that a waiting writer sees the file gone
  ::close(fd_);
}

}  // namespace uavvlc
