// The project's one parallel loop: ParallelFor runs body(i) for every i in [first, last) on TBB's workers
// (in the caller's task_arena, if any), and makes the loop's start and join visible to ThreadSanitizer.
// Owns: the loop and those two happens-before edges. Does not own: arenas and thread counts (callers wrap
// the call in their tbb::task_arena), what the body does (it must write only its own slots).
//
// Why: TSan learns happens-before from instrumented code and from the calls it intercepts. Debian's libtbb
// is not built with -fsanitize=thread; it hands a loop's tasks to its workers through its own lock-free
// queues and task pool, which TSan cannot see. Two kinds of false report follow (355 in one raster test
// before this header): (1) every write the caller makes before the loop and every read after it, against the
// task bodies; (2) TBB's own bookkeeping, inlined from its headers into our code (the start_for task, the
// range, the partitioner's tree nodes, the wait context and their std::atomic members), made by one thread
// and used by another. Under TSan only, this header removes both, without a suppression:
//  (1) edges: the caller releases a token before the loop and every task acquires it first; every task
//      releases a second token last and the caller acquires it after the loop — exactly the edges libtbb
//      provides. No task acquires what another task released, so races between tasks stay visible.
//  (2) a TBB worker thread's accesses outside loop bodies are not tracked: a task_scheduler_observer puts a
//      worker into TSan's ignore mode when it enters the loop's arena, and each task body resumes tracking
//      for its own duration. So every access a loop body makes is checked, on workers and on the caller, and
//      so is everything the caller does; only TBB's machinery on the workers is ignored.
// Without TSan the wrapper is tbb::parallel_for itself (no extra code).
#pragma once

#include <tbb/parallel_for.h>

#if defined(__SANITIZE_THREAD__)
#define XS_TSAN_EDGES 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define XS_TSAN_EDGES 1
#endif
#endif

#ifdef XS_TSAN_EDGES
#include <sanitizer/tsan_interface.h>
#include <tbb/task_scheduler_observer.h>

// TSan's per-thread ignore switches (its dynamic-annotations interface; not declared by tsan_interface.h).
extern "C" void AnnotateIgnoreReadsBegin(const char* file, int line);
extern "C" void AnnotateIgnoreReadsEnd(const char* file, int line);
extern "C" void AnnotateIgnoreWritesBegin(const char* file, int line);
extern "C" void AnnotateIgnoreWritesEnd(const char* file, int line);
#endif

namespace xs::core {

#ifdef XS_TSAN_EDGES
namespace tsan_detail {
inline thread_local bool t_ignoring = false;  // a TBB worker outside every loop body: untracked
inline thread_local int t_body_depth = 0;     // loop bodies running on this thread (nested loops)
inline void IgnoreEnd() {
  AnnotateIgnoreReadsEnd(__FILE__, __LINE__);
  AnnotateIgnoreWritesEnd(__FILE__, __LINE__);
  t_ignoring = false;
}
// Ends ignore mode as a worker exits, before TSan's thread-exit check ("finished with ignores enabled").
struct EndIgnoreAtThreadExit {
  ~EndIgnoreAtThreadExit() { t_ignoring ? IgnoreEnd() : void(); }
};
inline thread_local EndIgnoreAtThreadExit t_end_at_exit;
inline void IgnoreBegin() {
  (void)&t_end_at_exit;  // registers its destructor on this thread
  AnnotateIgnoreReadsBegin(__FILE__, __LINE__);
  AnnotateIgnoreWritesBegin(__FILE__, __LINE__);
  t_ignoring = true;
}
class WorkerIgnoreObserver final : public tbb::task_scheduler_observer {
 public:
  WorkerIgnoreObserver() { observe(true); }
  ~WorkerIgnoreObserver() override { observe(false); }
  void on_scheduler_entry(bool worker) override {
    worker && !t_ignoring && !t_body_depth ? IgnoreBegin() : void();
  }
};
}  // namespace tsan_detail
#endif

// What one parallel region does for TSan (nothing without it). On the spawning thread: construct it, then
// Spawn() (releases the start token) just before the region. Each task calls TaskBegin() first and
// TaskEnd(its result) last; Join() after the region, on the spawning thread, acquires what every task
// released.
class ParallelRegionEdges {
 public:
  // Just before the region, on the spawning thread, after everything the tasks will read is written.
  void Spawn() const {
#ifdef XS_TSAN_EDGES
    __tsan_release(const_cast<char*>(&start_));
#endif
  }
  // Returns whether this thread was an untracked worker (to be restored by TaskEnd).
  bool TaskBegin() const {
#ifdef XS_TSAN_EDGES
    const bool was_ignoring = tsan_detail::t_ignoring;
    if (was_ignoring) tsan_detail::IgnoreEnd();
    ++tsan_detail::t_body_depth;
    __tsan_acquire(const_cast<char*>(&start_));
    return was_ignoring;
#else
    return false;
#endif
  }
  void TaskEnd([[maybe_unused]] bool was_ignoring) const {
#ifdef XS_TSAN_EDGES
    __tsan_release(const_cast<char*>(&join_));
    --tsan_detail::t_body_depth;
    if (was_ignoring) tsan_detail::IgnoreBegin();
#endif
  }
  void Join() const {
#ifdef XS_TSAN_EDGES
    __tsan_acquire(const_cast<char*>(&join_));
#endif
  }

 private:
#ifdef XS_TSAN_EDGES
  tsan_detail::WorkerIgnoreObserver observer_;
#endif
  char start_ = 0;  // only their addresses are used: TSan's sync objects
  char join_ = 0;
};

// tbb::parallel_for(first, last, body), with what TSan needs (above). `Index` is an integer type.
template <typename Index, typename Body>
void ParallelFor(Index first, Index last, const Body& body) {
  const ParallelRegionEdges edges;
  const auto task = [&](Index i) {
    const bool was_ignoring = edges.TaskBegin();
    body(i);
    edges.TaskEnd(was_ignoring);
  };
  edges.Spawn();  // after `task` is made: the workers read it
  tbb::parallel_for(first, last, task);
  edges.Join();
}

}  // namespace xs::core
