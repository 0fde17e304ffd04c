// Proves what the TSan build can see at robotour's TBB boundary (docs/testing.md, "Sanitizers").
//   tsan_tbb_probe join  A parallel_for writes one slot per iteration and the caller reads every
//                        slot after it returns: ordered by TBB's join, so TSan must stay silent.
//                        With an uninstrumented libtbb it reports a race here
//                        (bench/log/sanitizers_and_ci.md, "TSan with a TSan-built oneTBB").
//   tsan_tbb_probe race  Two iterations that are sure to run at once on two threads write one
//                        plain variable: a real race inside a parallel_for body, which TSan must
//                        report. Guards against a TBB or a suppression that hides races in our code.
// Exit 0 when the run ends normally; TSan (halt_on_error) ends a reported run with its exit code.
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace {

int join_is_ordered() {
  constexpr int kSlots = 4096;  // enough iterations for TBB to split the range over both threads
  std::vector<double> slots(kSlots, 0.0);
  tbb::task_arena arena(2);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, kSlots), [&](const tbb::blocked_range<int>& r) {
      for (int i = r.begin(); i != r.end(); ++i) slots[static_cast<std::size_t>(i)] = 0.5 * i;
    });
  });
  double sum = 0.0;
  for (double s : slots) sum += s;
  const double expected = 0.5 * (kSlots - 1) * kSlots / 2.0;
  std::printf("join: sum %.1f (expected %.1f)\n", sum, expected);
  return sum == expected ? 0 : 1;
}

int racy_body() {
  // Relaxed flags: each iteration waits until the other has started, so the two run on two
  // threads at once, and relaxed operations give TSan no happens-before edge between them.
  std::atomic<int> started{0};
  long shared = 0;  // the deliberate race: written by both iterations without synchronisation
  std::atomic<bool> both{false};
  tbb::task_arena arena(2);
  arena.execute([&] {
    tbb::parallel_for(0, 2, [&](int) {
      started.fetch_add(1, std::memory_order_relaxed);
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (started.load(std::memory_order_relaxed) < 2 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::yield();
      if (started.load(std::memory_order_relaxed) == 2) both.store(true, std::memory_order_relaxed);
      shared = shared + 1;
    });
  });
  std::printf("race: both iterations ran at once: %s; shared = %ld\n", both.load() ? "yes" : "no", shared);
  return both.load() ? 0 : 2;  // 2: TBB ran both on one thread, so the probe proves nothing
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc == 2 ? argv[1] : "";
  if (mode == "join") return join_is_ordered();
  if (mode == "race") return racy_body();
  std::fprintf(stderr, "usage: %s join|race\n", argv[0]);
  return 2;
}
