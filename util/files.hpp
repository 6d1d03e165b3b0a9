#pragma once
// Files written whole or not at all: the bench documents, and the progress files of
// long-running planners that a stopped process continues from.
#include <cstddef>
#include <string>

namespace uavvlc {

// Writes atomically: FILE.tmp.<pid>, then rename. Throws InputError on failure.
// `flag` names the option the path came from in messages.
void write_file_atomic(const std::string& path, const std::string& content, const std::string& flag = "--out");
// The file an output `path` names: a symbolic link's target (so that writing replaces the
// target, not the link); InputError naming `flag` when it exists and is not a regular file
// (a FIFO or device would be replaced by a regular file, or block).
std::string output_target(const std::string& path, const std::string& flag);
// Fails early (InputError) when `path` could not be written later.
void check_writable(const std::string& path, const std::string& flag = "--out");

// The most the suite reads from one input file (a bench document with --record-paths of a
// large sweep is tens of MB): a larger file, or an endless device, is refused, not read
// until memory runs out.
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;

// The whole of the text file `path`; InputError "<what> <path>: ..." when it cannot be read,
// is a folder, holds more than `cap` bytes (checked before reading a regular file, while
// reading anything else) or holds a NUL byte (binary data, e.g. /dev/zero: never text).
std::string read_text_capped(const std::string& path, const std::string& what, std::size_t cap = kMaxInputBytes);

// InputError when the output `out` (named by `out_flag`) is the same file as the input `in`
// (named by `in_flag`): compared as files (device and inode, through links and other
// spellings), so that writing the output can never destroy what it is computed from.
void refuse_same_file(const std::string& out, const std::string& out_flag, const std::string& in,
                      const std::string& in_flag);

}  // namespace uavvlc
