#include "core/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace antenna {

int ParallelThreads(int wanted, std::int64_t n) {
  const int hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::int64_t threads = wanted > 0 ? wanted : hardware;
  return static_cast<int>(std::max<std::int64_t>(1, std::min(threads, n)));
}

bool ParallelFor(std::int64_t n, const ParallelForOptions& options, const std::function<void(std::int64_t)>& body) {
  if (n <= 0) return true;
  const std::int64_t chunk = std::max<std::int64_t>(1, options.chunk);
  std::atomic<std::int64_t> next{0};
  std::atomic<bool> stop{false}, time_up{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::int64_t error_item = std::numeric_limits<std::int64_t>::max();
  const auto worker = [&] {
    while (!stop) {
      const std::int64_t begin = next.fetch_add(chunk);
      if (begin >= n) return;
      if (options.control && options.control->TimeUp()) {
        time_up = true;
        return;
      }
      const std::int64_t end = std::min(n, begin + chunk);
      for (std::int64_t k = begin; k < end; ++k) {
        try {
          body(k);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (k < error_item) {
            error_item = k;
            error = std::current_exception();
          }
          stop = true;
          return;
        }
        if (options.progress) options.progress->Advance();
      }
    }
  };
  const int threads = ParallelThreads(options.threads, (n + chunk - 1) / chunk);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return !time_up;
}

}  // namespace antenna
