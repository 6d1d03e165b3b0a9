#pragma once
// Whole-file reads that also take gzip-compressed files: the large committed documents
// (results/paper-budget/) are stored as FILE.json.gz, and every reader of the suite (merge,
// --config, --resume, score) reads them as it reads FILE.json.
#include <cstddef>
#include <string>

namespace uavvlc {

// The file's bytes, inflated when it is gzip data (zlib reads a plain file as it is).
// InputError "<what> <path>: cannot be read" when it cannot be opened, or is a damaged gzip file.
// At most `cap` bytes once inflated (InputError "... larger than N MiB" past it).
std::string read_file_maybe_gzip(const std::string& path, const std::string& what,
                                 std::size_t cap = std::size_t{1} << 30);

}  // namespace uavvlc
