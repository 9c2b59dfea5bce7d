#pragma once
/// @file
/// `gouge::ThreadPool`: a fixed team of threads that runs one function on n fixed blocks of work.
///
/// The simulation's threads (Simulation::set_threads) go through it. The calling thread does
/// block 0 and the workers blocks 1 … n − 1, so which block a thread gets never changes and a
/// caller that reduces the blocks' results in block order gets the same bits for every run.
///
/// Waiting threads spin for a few microseconds, then sleep on a futex (std::atomic::wait): the
/// hand-over between steps is fast on cores of their own, and a machine busy with other work
/// loses no time slices to spinning (OpenMP's default policy, measured: a 32 × 32 run with 2
/// threads beside one other process took 30 times longer than with 1 thread; docs/performance.md).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>
#include <type_traits>
#include <vector>

namespace gouge {

/// A value on cache lines of its own: per-thread data in an array, which threads would otherwise
/// slow each other down by writing to the same line (false sharing).
template <class T>
struct alignas(64) Padded {
  T value{};
};

/// A fixed team of threads (see the file comment).
class ThreadPool {
 public:
  /// A team of n threads: the caller of run() and n − 1 workers (n ≥ 1; n = 1 starts none).
  explicit ThreadPool(unsigned n);
  /// A new team of the same size (a copied simulation gets threads of its own).
  ThreadPool(const ThreadPool& other) : ThreadPool(other.size()) {}
  ThreadPool& operator=(const ThreadPool&) = delete;
  ~ThreadPool();

  /// Number of blocks run() splits the work into (the team's size).
  [[nodiscard]] unsigned size() const noexcept { return static_cast<unsigned>(workers_.size()) + 1; }

  /// Calls f(block) for block = 0 … size() − 1, block 0 on the calling thread, and returns when
  /// every call has returned. An exception from any call is rethrown here (the lowest block's).
  /// Not reentrant: f must not call run() of the same pool.
  template <class F>
  void run(F&& f) {
    using Fn = std::remove_reference_t<F>;
    run_erased([](void* fn, unsigned block) { (*static_cast<Fn*>(fn))(block); },
               const_cast<void*>(static_cast<const void*>(std::addressof(f))));
  }

  /// Calls f(block, first, last) for the chunks [first, last) of `chunk` items that [0, count)
  /// splits into, chunk c on block c mod size(): interleaved, so that work that varies along the items
  /// is shared evenly, and the same chunks on the same blocks for a given count and size.
  template <class F>
  void run_chunks(std::size_t count, std::size_t chunk, F&& f) {
    const std::size_t stride = chunk * size();
    run([&](unsigned b) {
      for (std::size_t first = chunk * b; first < count; first += stride) f(b, first, std::min(count, first + chunk));
    });
  }

 private:
  using Task = void (*)(void*, unsigned);
  void run_erased(Task task, void* fn);
  void work(unsigned block);

  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;  // per block
  Task task_ = nullptr;
  void* fn_ = nullptr;
  std::atomic<unsigned> generation_{0};  // bumped to start a round (or to stop)
  std::atomic<unsigned> pending_{0};     // workers still running this round
  std::atomic<bool> stop_{false};
};

}  // namespace gouge
