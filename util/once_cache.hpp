#pragma once
// A memo that computes each key's value exactly once, however many threads ask for it
// at the same time: the first caller computes, the others wait on its shared_future.
// (Checking a plain map and computing on a miss lets concurrent callers all miss.)
#include <future>
#include <map>
#include <mutex>
#include <utility>

namespace uavvlc {

/// Thread-safe compute-once cache: get(key, fn) runs fn() at most once per key.
/// If fn throws, every waiter of that call sees the exception and the key is forgotten,
/// so a later call may try again.
template <class Key, class Value>
class OnceCache {
 public:
  template <class Fn>
  Value get(const Key& key, Fn&& fn) {
    std::unique_lock<std::mutex> lock(mu_);
    if (const auto it = memo_.find(key); it != memo_.end()) {
      const std::shared_future<Value> f = it->second;
      lock.unlock();
      return f.get();
    }
    std::promise<Value> promise;
    memo_.emplace(key, promise.get_future().share());
    lock.unlock();
    try {
      promise.set_value(fn());
    } catch (...) {
      promise.set_exception(std::current_exception());
      const std::lock_guard<std::mutex> relock(mu_);
      const std::shared_future<Value> f = memo_.at(key);
      memo_.erase(key);
      return f.get();  // rethrows
    }
    const std::lock_guard<std::mutex> relock(mu_);
    return memo_.at(key).get();
  }

 private:
  std::mutex mu_;
  std::map<Key, std::shared_future<Value>> memo_;
};

}  // namespace uavvlc
