// The MPI transport: rank 0 hands out runs on request and gathers the rows.
//
// Protocol (all messages are text; each rank's main thread polls with
// MPI_Iprobe and sleeps between polls):
//   worker → 0  REQUEST   {} (a free slot) or {"index", "row"} (a slot finished a run and is free again)
//   0 → worker  TASK      a run index, or NO_MORE (that slot is done)
//   worker → 0  SIGNALLED the signal this rank received: rank 0 stops the sweep everywhere
//   0 → worker  INTERRUPT the signal to stop this rank's runs with
//   0 → worker  DONE      every slot of every rank is done: finalise
// Each REQUEST gets exactly one reply, so rank 0 knows every slot's state; a
// task that reaches a rank already stopping is returned unrun.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <mpi.h>
#include <nlohmann/json.hpp>

#include "sweep/ranks.hpp"

namespace gp::sweep {

namespace {

enum Tag : int { kRequest = 1, kTask = 2, kNoMore = 3, kSignalled = 4, kInterrupt = 5, kDone = 6 };
constexpr auto kPoll = std::chrono::milliseconds(2);

void send_text(int to, Tag tag, const std::string& s) {
  MPI_Send(s.data(), int(s.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

struct Message {
  int source, tag;
  std::string text;
};

std::optional<Message> poll(int source) {
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return std::nullopt;
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(std::size_t(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return Message{st.MPI_SOURCE, st.MPI_TAG, std::move(text)};
}

// This rank's run slots: each handed-out run goes on its own thread; the main thread collects.
class Slots {
 public:
  explicit Slots(const SweepHooks& hooks) : hooks_(hooks) {}
  ~Slots() {
    for (auto& [i, t] : threads_) t.join();
  }
  void start(std::size_t index) {
    std::lock_guard<std::mutex> lock(m_);
    ++busy_;
    threads_.emplace(index, std::thread([this, index] {
      SweepRow row = hooks_.execute(index);
      std::lock_guard<std::mutex> lock(m_);
      done_.emplace_back(index, std::move(row));
      --busy_;
    }));
  }
  std::vector<std::pair<std::size_t, SweepRow>> collect() {
    std::vector<std::pair<std::size_t, SweepRow>> out;
    {
      std::lock_guard<std::mutex> lock(m_);
      out.swap(done_);
    }
    for (const auto& [i, row] : out) {
      auto it = threads_.find(i);
      it->second.join();
      threads_.erase(it);
    }
    return out;
  }
  int busy() {
    std::lock_guard<std::mutex> lock(m_);
    return busy_;
  }

 private:
  const SweepHooks& hooks_;
  std::mutex m_;
  int busy_ = 0;
  std::map<std::size_t, std::thread> threads_;  // touched by the main thread only
  std::vector<std::pair<std::size_t, SweepRow>> done_;
};

std::string finished_message(std::size_t index, const SweepRow& row) {
  return nlohmann::json{{"index", index}, {"row", row_to_json(row)}}.dump();
}

int coordinate(const Ranks& r, const std::vector<std::size_t>& order, int jobs, const SweepHooks& hooks) {
  Slots local(hooks);
  std::size_t next = 0;
  int stopping = 0;
  std::vector<int> closed(std::size_t(r.size), 0);  // slots of each rank told NO_MORE
  auto take = [&]() -> std::optional<std::size_t> {
    if (stopping || next >= order.size()) return std::nullopt;
    return order[next++];
  };
  auto stop_everyone = [&](int sig, int signalled_rank) {
    if (stopping) return;
    stopping = sig;
    if (signalled_rank != 0) hooks.request_stop(sig);
    for (int k = 1; k < r.size; ++k)
      if (k != signalled_rank) send_text(k, kInterrupt, std::to_string(sig));
  };
  for (;;) {
    if (!stopping && hooks.stop_signal() != 0) stop_everyone(hooks.stop_signal(), 0);
    for (auto& [i, row] : local.collect()) hooks.on_finish(i, "rank 0", row);
    while (local.busy() < jobs) {
      const auto i = take();
      if (!i) break;
      hooks.on_start(*i, "rank 0");
      local.start(*i);
    }
    while (auto msg = poll(MPI_ANY_SOURCE)) {
      const std::string worker = fmt::format("rank {}", msg->source);
      if (msg->tag == kSignalled) {
        stop_everyone(std::atoi(msg->text.c_str()), msg->source);
      } else if (msg->tag == kRequest) {
        const auto j = nlohmann::json::parse(msg->text);
        if (j.contains("row")) hooks.on_finish(j.at("index").get<std::size_t>(), worker, row_from_json(j.at("row")));
        if (const auto i = take()) {
          hooks.on_start(*i, worker);
          send_text(msg->source, kTask, std::to_string(*i));
        } else {
          send_text(msg->source, kNoMore, "");
          ++closed[std::size_t(msg->source)];
        }
      }
    }
    hooks.tick();
    bool finished = local.busy() == 0 && (stopping || next >= order.size());
    for (int k = 1; k < r.size; ++k) finished = finished && closed[std::size_t(k)] >= jobs;
    if (finished) break;
    std::this_thread::sleep_for(kPoll);
  }
  for (int k = 1; k < r.size; ++k) send_text(k, kDone, "");
  return stopping;
}

int serve(int jobs, const SweepHooks& hooks) {
  Slots slots(hooks);
  bool told = false, interrupted = false, done = false;
  for (int s = 0; s < jobs; ++s) send_text(0, kRequest, "{}");
  while (!done) {
    // A signal of our own goes to rank 0 before the rows of the runs it interrupted.
    if (const int sig = hooks.stop_signal(); sig != 0 && !told && !interrupted) {
      send_text(0, kSignalled, std::to_string(sig));
      told = true;
    }
    for (auto& [i, row] : slots.collect()) send_text(0, kRequest, finished_message(i, row));
    while (auto msg = poll(0)) {
      if (msg->tag == kTask) {
        const std::size_t i = std::stoul(msg->text);
        if (hooks.stop_signal() != 0) send_text(0, kRequest, finished_message(i, hooks.not_run(i)));
        else slots.start(i);
      } else if (msg->tag == kInterrupt) {
        interrupted = true;
        hooks.request_stop(std::atoi(msg->text.c_str()));
      } else if (msg->tag == kDone) {
        done = true;
      }
    }
    if (!done) std::this_thread::sleep_for(kPoll);
  }
  return hooks.stop_signal();
}

}  // namespace

bool built_with_mpi() { return true; }

Ranks start_ranks() {
  Ranks r;
  if (!launched_by_mpi_launcher()) return r;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  r.mpi = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &r.size);
  if (provided < MPI_THREAD_FUNNELED) {
    if (r.rank == 0) std::fprintf(stderr, "grainpulse: this MPI library does not support MPI_THREAD_FUNNELED\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return r;
}

void finish_ranks(const Ranks& r) {
  if (r.mpi) MPI_Finalize();
}

void abort_ranks(const Ranks& r, int code) {
  if (r.mpi && r.size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  if (r.mpi) MPI_Finalize();
  std::exit(code);
}

std::string broadcast_string(const Ranks& r, const std::string& value) {
  if (!r.mpi || r.size == 1) return value;
  long long n = (long long)value.size();
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::string s = r.rank == 0 ? value : std::string(std::size_t(n), '\0');
  MPI_Bcast(s.data(), int(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return s;
}

int broadcast_int(const Ranks& r, int value) {
  if (!r.mpi || r.size == 1) return value;
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

int run_ranks(const Ranks& r, const std::vector<std::size_t>& order, int jobs, const SweepHooks& hooks) {
  if (!r.mpi || r.size == 1) return run_local(order, jobs, hooks);
  return r.rank == 0 ? coordinate(r, order, jobs, hooks) : serve(jobs, hooks);
}

}  // namespace gp::sweep
