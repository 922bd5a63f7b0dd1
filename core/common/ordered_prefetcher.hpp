#pragma once
// Computes items 0..n-1 on worker threads ahead of a consumer that takes them in order, never
// more than `lookahead` ahead. With no workers, items are computed when taken.
#include <condition_variable>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace dynalabel {

template <typename T>
class OrderedPrefetcher {
 public:
  OrderedPrefetcher(std::size_t n, int workers, std::size_t lookahead,
                    std::function<T(std::size_t)> make)
      : n_(n), lookahead_(std::max<std::size_t>(1, lookahead)), make_(std::move(make)) {
    for (int w = 0; w < workers; ++w) threads_.emplace_back([this] { work(); });
  }
  ~OrderedPrefetcher() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  OrderedPrefetcher(const OrderedPrefetcher&) = delete;
  OrderedPrefetcher& operator=(const OrderedPrefetcher&) = delete;

  /// Item i; call with i = 0, 1, 2, ... Rethrows what computing it threw.
  T take(std::size_t i) {
    if (threads_.empty()) return make_(i);
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return ready_.count(i) > 0; });
    Slot slot = std::move(ready_.at(i));
    ready_.erase(i);
    consumed_ = i + 1;
    lock.unlock();
    cv_.notify_all();
    if (slot.error) std::rethrow_exception(slot.error);
    return std::move(*slot.value);
  }

 private:
  struct Slot {
    std::optional<T> value;
    std::exception_ptr error;
  };
  void work() {
    for (;;) {
      std::size_t i;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [&] { return stop_ || (next_ < n_ && next_ < consumed_ + lookahead_); });
        if (stop_) return;
        i = next_++;
      }
      Slot slot;
      try {
        slot.value.emplace(make_(i));
      } catch (...) {
        slot.error = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ready_.emplace(i, std::move(slot));
      }
      cv_.notify_all();
    }
  }

  std::size_t n_, lookahead_;
  std::function<T(std::size_t)> make_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::size_t, Slot> ready_;
  std::size_t next_ = 0, consumed_ = 0;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace dynalabel
