#include "util/gzip.hpp"

#include <memory>

#include <zlib.h>

#include "util/errors.hpp"

namespace uavvlc {

std::string read_file_maybe_gzip(const std::string& path, const std::string& what, std::size_t cap) {
  const std::unique_ptr<gzFile_s, int (*)(gzFile)> f(gzopen(path.c_str(), "rb"), &gzclose);
  if (!f) throw InputError(what + " " + path + ": cannot be read");
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const int n = gzread(f.get(), buf, sizeof buf);
    if (n < 0) {
      int code = 0;
      throw InputError(what + " " + path + ": cannot be read (damaged gzip data: " + gzerror(f.get(), &code) + ")");
    }
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > cap)
      throw InputError(what + " " + path + ": larger than " + std::to_string(cap >> 20) +
                       " MiB once inflated, the most the suite reads from one input file");
    out.append(buf, static_cast<std::size_t>(n));
  }
  // At the end of a cut-off stream gzread returns what it has and flags Z_BUF_ERROR.
  int code = Z_OK;
  const char* message = gzerror(f.get(), &code);
  if (code != Z_OK)
    throw InputError(what + " " + path + ": cannot be read (damaged gzip data: " + message + ")");
  return out;
}

}  // namespace uavvlc
