// BatchHelper: each job of a batch runs once, on the caller or the helper,
// and a job's exception comes out of run on the caller, from either thread.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "parallel/batch_helper.h"

using tetfront::parallel::BatchHelper;

TEST_CASE("BatchHelper: every job of every batch runs once", "[parallel][batch_helper]") {
  BatchHelper helper;
  for (int batch = 0; batch < 200; ++batch) {
    const int n = batch % 40;  // empty batches too
    std::vector<std::atomic<int>> runs(n);
    for (auto& r : runs) r.store(0);
    std::atomic<bool> bad_thread{false};  // Catch2 asserts on this thread only
    helper.run(n, [&](int i, int thread) {
      if (thread != 0 && thread != 1) bad_thread.store(true);
      runs[i].fetch_add(1);
    });
    REQUIRE_FALSE(bad_thread.load());
    for (int i = 0; i < n; ++i) REQUIRE(runs[i].load() == 1);
  }
}

TEST_CASE("BatchHelper: a job that throws on either thread throws from run",
          "[parallel][batch_helper]") {
  BatchHelper helper;
  SECTION("on the helper: the caller's job waits until the helper's has thrown") {
    std::atomic<bool> thrown{false};
    const auto job = [&](int, int thread) {
      if (thread == 1) {
        thrown.store(true);
        throw std::runtime_error("helper job failed");
      }
      while (!thrown.load()) {
      }
    };
    CHECK_THROWS_WITH(helper.run(1000, job), "helper job failed");
  }
  SECTION("on the caller") {
    CHECK_THROWS_WITH(helper.run(1000, [](int, int thread) {
                        if (thread == 0) throw std::runtime_error("caller job failed");
                      }),
                      "caller job failed");
  }
  // Nothing of the failed batch is left over: the next one runs whole.
  std::vector<std::atomic<int>> runs(64);
  for (auto& r : runs) r.store(0);
  helper.run(64, [&](int i, int) { runs[i].fetch_add(1); });
  for (auto& r : runs) CHECK(r.load() == 1);
}
