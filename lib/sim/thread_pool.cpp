#include <gouge/sim/thread_pool.hpp>

#include <chrono>
#include <stdexcept>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace gouge {
namespace {

// A waiting thread spins with pause instructions (about 50 µs), then yields its core to any other
// runnable thread while it checks again, for up to yield_time, and only then sleeps on a futex:
// a sleeping thread takes hundreds of µs to wake on a virtual machine, longer than the serial
// parts of a large sample's step, while yielding costs nothing on cores of their own and gives
// the core away on a busy machine.
constexpr int spins = 2048;
constexpr auto yield_time = std::chrono::milliseconds(2);

void relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Returns once a differs from old (acquire).
void await_change(const std::atomic<unsigned>& a, unsigned old) noexcept {
  for (int k = 0; k < spins; ++k) {
    if (a.load(std::memory_order_acquire) != old) return;
    relax();
  }
  const auto until = std::chrono::steady_clock::now() + yield_time;
  while (std::chrono::steady_clock::now() < until) {
    for (int k = 0; k < 16; ++k) {
      if (a.load(std::memory_order_acquire) != old) return;
      std::this_thread::yield();
    }
  }
  while (a.load(std::memory_order_acquire) == old) a.wait(old, std::memory_order_acquire);
}

}  // namespace

ThreadPool::ThreadPool(unsigned n) : errors_(n) {
  if (n == 0) throw std::invalid_argument("a thread pool needs at least 1 thread");
  workers_.reserve(n - 1);
  for (unsigned b = 1; b < n; ++b) workers_.emplace_back([this, b] { work(b); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::work(unsigned block) {
  unsigned seen = 0;
  for (;;) {
    await_change(generation_, seen);
    // the next round cannot start before this one has ended (run() waits for every worker)
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    try {
      task_(fn_, block);
    } catch (...) {
      errors_[block] = std::current_exception();
    }
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

void ThreadPool::run_erased(Task task, void* fn) {
  if (workers_.empty()) {
    task(fn, 0);
    return;
  }
  task_ = task;
  fn_ = fn;
  pending_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  try {
    task(fn, 0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  for (unsigned left = pending_.load(std::memory_order_acquire); left != 0;
       left = pending_.load(std::memory_order_acquire))
    await_change(pending_, left);
  for (std::exception_ptr& e : errors_) {
    if (!e) continue;
    const std::exception_ptr first = e;
    for (std::exception_ptr& other : errors_) other = nullptr;
    std::rethrow_exception(first);
  }
}

}  // namespace gouge
