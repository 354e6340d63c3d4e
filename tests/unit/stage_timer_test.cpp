// StageTimer: one figure per stop, in the list and in the trace alike.
#include "weft/core/stage_timer.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "weft/core/trace.hpp"

namespace weft {
namespace {

TEST(StageTimer, StopsOnceIntoItsListAndTheTrace) {
  std::vector<double> ms;
  trace::start();
  {
    StageTimer timer(&ms, "timed_stage");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const double first = timer.stop();
    EXPECT_GE(first, 2.0);           // slept 2 ms inside it
    EXPECT_EQ(timer.stop(), first);  // a second stop changes nothing
  }                                  // ... nor does the destructor
  trace::stop();
  ASSERT_EQ(ms.size(), 1u);
  const std::vector<trace::Event> events = trace::events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].name, "timed_stage");
  EXPECT_EQ(events[0].category, "stage");
  EXPECT_NEAR(events[0].duration_us / 1000, ms[0], 0.5);  // two reads of the same clock, microseconds apart
}

TEST(StageTimer, TheDestructorStopsAnUnstoppedTimer) {
  std::vector<double> ms;
  { StageTimer timer(&ms, "unstopped"); }
  EXPECT_EQ(ms.size(), 1u);
}

}  // namespace
}  // namespace weft
