#include "util/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "util/errors.hpp"

namespace uavvlc {

void check_writable(const std::string& path, const std::string& flag) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(flag + " " + path + ": the folder " + dir.string() + " does not exist");
  if (fs::is_directory(p, ec)) throw InputError(flag + " " + path + ": is a folder, not a file");
  if (access(dir.c_str(), W_OK) != 0) throw InputError(flag + " " + path + ": the folder is not writable");
  // access() says yes to root everywhere: try for real with the temp name the write will use.
  const std::string probe = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream f(probe, std::ios::binary | std::ios::app);
    if (!f) throw InputError(flag + " " + path + ": cannot be written (cannot create " + probe + ")");
  }
  std::remove(probe.c_str());
}

void write_file_atomic(const std::string& path, const std::string& content, const std::string& flag) {
  check_writable(path, flag);
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  // POSIX calls, so that a full disk (ENOSPC at write, or only at fsync/close on some file
  // systems) is seen and named; the previous complete file stays until the rename.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(flag + " " + path + ": cannot write " + tmp + ": " + std::strerror(errno));
  auto fail = [&](const char* what) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    std::remove(tmp.c_str());
    throw InputError(flag + " " + path + ": " + what + " " + tmp + " failed: " + why + " (the previous " + path +
                     ", if any, is unchanged)");
  };
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("writing");
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("syncing");
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(flag + " " + path + ": closing " + tmp + " failed: " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(flag + " " + path + ": cannot rename " + tmp + " to " + path + ": " + why);
  }
}

}  // namespace uavvlc
