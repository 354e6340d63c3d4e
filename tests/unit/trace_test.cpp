// The trace recorder: off by default, and its output is valid Chrome trace-event JSON.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "weft/core/trace.hpp"
#include "weft/kernels/integral.hpp"

namespace weft {
namespace {

// Every event of the trace event format needs ph, ts, pid, tid and name; complete events ("X") need dur.
void expect_valid_trace_events(const nlohmann::json& trace) {
  ASSERT_TRUE(trace.contains("traceEvents") && trace["traceEvents"].is_array());
  for (const auto& e : trace["traceEvents"]) {
    for (const char* field : {"ph", "ts", "pid", "tid", "name"}) EXPECT_TRUE(e.contains(field)) << e.dump();
    EXPECT_TRUE(e["ts"].is_number() && e["pid"].is_number_integer() && e["tid"].is_number_integer()) << e.dump();
    EXPECT_TRUE(e["name"].is_string()) << e.dump();
    if (e["ph"] == "X") {
      ASSERT_TRUE(e.contains("dur") && e["dur"].is_number()) << e.dump();
      EXPECT_GE(e["dur"].get<double>(), 0.0);
      EXPECT_GE(e["ts"].get<double>(), 0.0);
    }
  }
}

TEST(Trace, OffByDefaultRecordsNothing) {
  EXPECT_FALSE(trace::enabled());
  { const trace::Scope scope("ignored", "test"); }
  EXPECT_TRUE(trace::events().empty());
}

TEST(Trace, ScopesNestAndCarryThreadNumbers) {
  trace::start();
  {
    const trace::Scope outer("outer", "test");
    { const trace::Scope inner("inner", "test", "detail"); }
    std::thread([] { const trace::Scope other("other thread", "test"); }).join();
  }
  trace::stop();
  { const trace::Scope after("after stop", "test"); }
  const auto events = trace::events();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].name, "inner/detail");
  EXPECT_EQ(events[1].name, "other thread");
  EXPECT_EQ(events[2].name, "outer");
  EXPECT_NE(events[1].thread, events[2].thread);
  EXPECT_LE(events[2].begin_us, events[0].begin_us);
  EXPECT_GE(events[2].begin_us + events[2].duration_us, events[0].begin_us + events[0].duration_us);
}

TEST(Trace, TheIntegralDispatcherRecordsOneScopePerCallNamingItsBackend) {
  trace::start();
  Image<float> depth(37, 11, 1, 0.5f);
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  integral::compute<double>(depth.view(), ctx);
  integral::compute<double>(depth.view(), ctx);
  trace::stop();
  const auto events = trace::events();
  ASSERT_EQ(events.size(), 2u);
  for (const auto& e : events) {
    EXPECT_EQ(e.name, "integral/reference");
    EXPECT_EQ(e.category, "kernel");
  }
}

TEST(Trace, ChromeJsonValidatesAgainstTheTraceEventFormat) {
  trace::start();
  { const trace::Scope scope("quoted \"name\"\\", "test"); }
  trace::stop();
  const nlohmann::json trace = nlohmann::json::parse(trace::chrome_json());
  expect_valid_trace_events(trace);
  std::set<std::string> names;
  for (const auto& e : trace["traceEvents"]) names.insert(e["name"].get<std::string>());
  EXPECT_EQ(names.count("quoted \"name\"\\"), 1u);
}

}  // namespace
}  // namespace weft
