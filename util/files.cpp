#include "util/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "util/errors.hpp"
#include "util/gzip.hpp"

namespace uavvlc {

std::string output_target(const std::string& path, const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(path);
  if (fs::is_symlink(fs::symlink_status(p, ec))) {  // written through to its target, never replaced
    p = fs::weakly_canonical(p, ec);
    if (ec) throw InputError(flag + " " + path + ": a symbolic link that cannot be followed: " + ec.message());
  }
  const auto st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st))
    throw InputError(flag + " " + path + ": is not a regular file (a FIFO, device or socket); outputs are written "
                     "as regular files only");
  return p.string();
}

void check_writable(const std::string& user_path, const std::string& flag) {
  namespace fs = std::filesystem;
  const std::string path = output_target(user_path, flag);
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

namespace {

// Whether the stream starts with gzip's magic bytes (1f 8b); the stream is rewound.
bool is_gzip(std::ifstream& f) {
  char magic[2] = {0, 0};
  f.read(magic, 2);
  const bool gz = f.gcount() == 2 && static_cast<unsigned char>(magic[0]) == 0x1f &&
                  static_cast<unsigned char>(magic[1]) == 0x8b;
  f.clear();
  f.seekg(0);
  return gz;
}

// Inflated text holds no NUL byte either.
std::string checked_text(std::string text, const std::string& path, const std::string& what) {
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(what + " " + path + ": binary data (a NUL byte at offset " + std::to_string(nul) +
                     " once inflated), not a text file");
  return text;
}

}  // namespace

std::string read_text_capped(const std::string& path, const std::string& what, std::size_t cap) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(what + " " + path + ": cannot be read (a folder)");
  const std::string too_big = what + " " + path + ": larger than " + std::to_string(cap >> 20) +
                              " MiB, the most the suite reads from one input file";
  if (fs::is_regular_file(path, ec) && fs::file_size(path, ec) > cap && !ec) throw InputError(too_big);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(what + " " + path + ": cannot be read");
  if (is_gzip(f)) return checked_text(read_file_maybe_gzip(path, what, cap), path, what);  // FILE.json.gz
  std::string text;
  std::string chunk(std::size_t{1} << 20, '\0');
  while (f) {  // devices and pipes have no size: the cap is checked as they are read
    f.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto n = static_cast<std::size_t>(f.gcount());
    if (const auto nul = std::string_view(chunk.data(), n).find('\0'); nul != std::string_view::npos)
      throw InputError(what + " " + path + ": binary data (a NUL byte at offset " + std::to_string(text.size() + nul) +
                       "), not a text file");
    if (text.size() + n > cap) throw InputError(too_big);
    text.append(chunk.data(), n);
  }
  if (f.bad()) throw InputError(what + " " + path + ": cannot be read");
  return text;
}

void refuse_same_file(const std::string& out, const std::string& out_flag, const std::string& in,
                      const std::string& in_flag) {
  std::error_code ec;
  if (!std::filesystem::equivalent(out, in, ec) || ec) return;  // either missing: not the same file
  throw InputError(out_flag + " " + out + " is the same file as " + in_flag + " " + in +
                   ": writing it would destroy the input; choose another " + out_flag);
}

void write_file_atomic(const std::string& user_path, const std::string& content, const std::string& flag) {
  check_writable(user_path, flag);
  const std::string path = output_target(user_path, flag);  // a symlink's target, replaced whole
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
