#pragma once
// Files written whole or not at all: the bench documents, and the progress files of
// long-running planners that a stopped process continues from.
#include <string>

namespace uavvlc {

// Writes atomically: FILE.tmp.<pid>, then rename. Throws InputError on failure.
// `flag` names the option the path came from in messages.
void write_file_atomic(const std::string& path, const std::string& content, const std::string& flag = "--out");
// Fails early (InputError) when `path` could not be written later.
void check_writable(const std::string& path, const std::string& flag = "--out");

}  // namespace uavvlc
