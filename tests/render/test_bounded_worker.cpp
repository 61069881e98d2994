// The worker thread behind the frame pipeline and the MP4 sink.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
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
