#include <algorithm>
#include <deque>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "sweep/runner.hpp"

namespace gp::sweep {

int run_local(const std::vector<std::size_t>& order, int jobs, const SweepHooks& hooks) {
  struct Event {
    bool finished;
    std::size_t index;
    int slot;
    SweepRow row;
  };
  std::mutex m;
  std::deque<Event> events;
  std::size_t next = 0;
  int running_slots = 0;

  auto slot_main = [&](int slot) {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard<std::mutex> lock(m);
        if (next >= order.size() || hooks.stop_signal() != 0) break;
        i = order[next++];
        events.push_back({false, i, slot, {}});
      }
      SweepRow row = hooks.execute(i);
      std::lock_guard<std::mutex> lock(m);
      events.push_back({true, i, slot, std::move(row)});
    }
    std::lock_guard<std::mutex> lock(m);
    --running_slots;
  };

  const int slots = std::max(1, std::min<int>(jobs, int(std::max<std::size_t>(1, order.size()))));
  running_slots = slots;
  std::vector<std::thread> pool;
  for (int s = 0; s < slots; ++s) pool.emplace_back(slot_main, s);
  // The coordinator: reports events and ticks while the slots work.
  for (;;) {
    std::deque<Event> batch;
    bool all_done;
    {
      std::lock_guard<std::mutex> lock(m);
      batch.swap(events);
      all_done = running_slots == 0;
    }
    for (auto& e : batch) {
      const std::string worker = fmt::format("job {}", e.slot);
      if (e.finished) hooks.on_finish(e.index, worker, e.row);
      else hooks.on_start(e.index, worker);
    }
    if (all_done) break;
    hooks.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& t : pool) t.join();
  return hooks.stop_signal();
}

}  // namespace gp::sweep
