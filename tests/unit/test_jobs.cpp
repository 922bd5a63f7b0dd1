// Jobs report progress from their worker threads (ICP pairs, simulated batches); the CLI's
// printer and the GUI's relay must see one report at a time.
#include <atomic>
#include <string>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/common/parallel.hpp"
#include "core/jobs/job.hpp"

namespace dynalabel {
namespace {

TEST(JobContext, ReportsFromSeveralThreadsReachTheCallbackOneAtATime) {
  std::atomic<int> inside{0};
  std::atomic<int> overlaps{0};
  std::size_t calls = 0;  // deliberately not atomic: a data race would lose counts
  std::string last_stage;
  const jobs::JobContext context(
      [&](const jobs::Progress& p) {
        if (inside.fetch_add(1) != 0) ++overlaps;
        ++calls;
        last_stage = p.stage;  // a std::string written concurrently corrupts the heap
        inside.fetch_sub(1);
      },
      jobs::CancelToken{});
  constexpr std::size_t kReports = 20000;
  const jobs::JobContext copy = context;  // copies share the lock
  parallelFor(kReports, 4, [&](std::size_t i) {
    (i % 2 ? copy : context).report(i % 3 ? "a stage with a long name" : "b", i, kReports);
  });
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(calls, kReports);
}

TEST(JobContext, WithoutACallbackReportingDoesNothingAndCancellingThrows) {
  const jobs::JobContext quiet;
  EXPECT_NO_THROW(quiet.report("stage", 1, 2));
  EXPECT_NO_THROW(quiet.throwIfCancelled());
  jobs::CancelToken cancel;
  const jobs::JobContext context([](const jobs::Progress&) {}, cancel);
  cancel.cancel();
  EXPECT_TRUE(context.cancelled());
  EXPECT_THROW(context.throwIfCancelled(), Cancelled);
}

}  // namespace
}  // namespace dynalabel
