// The worker threads behind the frame pipeline, the MP4 sink and the PNG sink's pool.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bounded_worker.hpp"

using gp::render::BoundedWorker;

TEST_CASE("a bounded worker handles every item once, in submission order, then stops", "[worker]") {
  std::vector<int> seen;
  bool stopped = false;
  BoundedWorker<int> w({nullptr, [&](int& x) { seen.push_back(x); }, [&] { stopped = true; }}, 2);
  for (int i = 0; i < 1000; ++i) w.submit(i);
  w.finish();
  REQUIRE(seen.size() == 1000);
  for (int i = 0; i < 1000; ++i) CHECK(seen[i] == i);
  CHECK(stopped);
  w.finish();  // idempotent
}

TEST_CASE("a bounded worker never holds more than its capacity of waiting items", "[worker]") {
  // The producer counts items submitted, the worker items taken; their
  // difference (waiting + the one in hand) can never exceed capacity + 1.
  std::atomic<int> submitted{0}, taken{0}, worst{0};
  const int capacity = 3;
  BoundedWorker<int> w({nullptr,
                        [&](int&) {
                          taken.fetch_add(1);
                          volatile double sink = 0;
                          for (int k = 0; k < 20000; ++k) sink = sink + k;  // slower than the producer
                        },
                        nullptr},
                       capacity);
  for (int i = 0; i < 200; ++i) {
    w.submit(i);
    const int in_flight = submitted.fetch_add(1) + 1 - taken.load();
    worst = std::max(worst.load(), in_flight);
  }
  w.finish();
  CHECK(taken == 200);
  CHECK(worst <= capacity + 1);
  CHECK(worst >= 2);  // the queue really filled up, so the bound was exercised
}

TEST_CASE("an error on the worker reaches the producer, drops the rest and still runs stop", "[worker]") {
  std::vector<int> seen;
  bool stopped = false;
  BoundedWorker<int> w({nullptr,
                        [&](int& x) {
                          if (x == 5) throw std::runtime_error("disk full at frame 5");
                          seen.push_back(x);
                        },
                        [&] { stopped = true; }},
                       2);
  bool thrown = false;
  try {
    for (int i = 0; i < 100; ++i) w.submit(i);
    w.finish();
  } catch (const std::runtime_error& e) {
    thrown = true;
    CHECK(std::string(e.what()) == "disk full at frame 5");
  }
  CHECK(thrown);
  CHECK_THROWS_WITH(w.finish(), "disk full at frame 5");  // and again: the error is kept
  CHECK(stopped);
  REQUIRE(seen.size() == 5);
  for (int i = 0; i < 5; ++i) CHECK(seen[i] == i);
}

TEST_CASE("a worker whose start fails throws from its constructor, before any item", "[worker]") {
  int handled = 0;
  CHECK_THROWS_WITH(BoundedWorker<int>({[] { throw std::runtime_error("no GL context"); }, [&](int&) { ++handled; },
                                        nullptr},
                                       2),
                    "no GL context");
  CHECK(handled == 0);
}

TEST_CASE("a pool of bounded workers handles every item exactly once, several at a time", "[worker]") {
  // Each item waits (briefly) for a second one to be in hand at the same time,
  // which one thread could never see.
  std::mutex mu;
  std::vector<int> count(400, 0);
  std::atomic<int> in_hand{0}, most_in_hand{0};
  BoundedWorker<int> pool({nullptr,
                           [&](int& x) {
                             const int now = in_hand.fetch_add(1) + 1;
                             most_in_hand = std::max(most_in_hand.load(), now);
                             for (int spin = 0; spin < 2000 && most_in_hand.load() < 2; ++spin)
                               std::this_thread::sleep_for(std::chrono::microseconds(50));
                             in_hand.fetch_sub(1);
                             std::lock_guard lock(mu);
                             ++count[static_cast<std::size_t>(x)];
                           },
                           nullptr},
                          4, 3);
  for (int i = 0; i < 400; ++i) pool.submit(i);
  pool.finish();
  for (int i = 0; i < 400; ++i) CHECK(count[static_cast<std::size_t>(i)] == 1);
  CHECK(most_in_hand >= 2);
}

TEST_CASE("an error on one thread of a pool reaches the producer and stops the others", "[worker]") {
  std::atomic<int> handled{0}, stops{0};
  BoundedWorker<int> pool({nullptr,
                           [&](int& x) {
                             if (x == 7) throw std::runtime_error("disk full at frame 7");
                             handled.fetch_add(1);
                           },
                           [&] { stops.fetch_add(1); }},
                          2, 3);
  auto feed = [&] {
    for (int i = 0; i < 10000; ++i) pool.submit(i);
    pool.finish();
  };
  CHECK_THROWS_WITH(feed(), "disk full at frame 7");
  CHECK_THROWS_WITH(pool.finish(), "disk full at frame 7");
  CHECK(stops == 3);          // every thread ran stop
  CHECK(handled < 10000 - 1);  // the rest was dropped, not handled
}
