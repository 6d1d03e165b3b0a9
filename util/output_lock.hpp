#pragma once
// One writer per output: two processes given the same --out would both run and the slower
// rename would silently drop the other's results. The writer holds an flock(2) on OUT.lock
// (beside the output's target) for its whole run; the lock dies with the process, so a
// killed run never blocks the next one.
#include <string>

namespace uavvlc {

class OutputLock {
 public:
  // InputError naming `flag`, the output, the lock file and the holder's pid when another
  // process holds the lock.
  OutputLock(const std::string& out, const std::string& flag);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace uavvlc
