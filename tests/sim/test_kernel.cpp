// The event kernel: delivery in (step, phase, seq) order, FIFO within a (step, phase), broadcast in
// subscription order, targeted sends, the end of the run, no time travel, independent kernels and
// the error path (every process still finishes, the failure is kept and the exception goes on).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sim/kernel.hpp"

namespace jamsim {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

// A toy model of the kernel's own: its phases, a payload carrying a tag and a bare timer. The
// kernel knows neither; the tests show it orders and routes them all the same.
enum class Phase : PhaseRank { first = 1, second = 2, third = 3, fourth = 4, fifth = 5, sixth = 6 };
using Tag = std::uint64_t;
struct Tagged {
  Step k;
  Tag value;
};
struct Tick {};

// What a process saw: its name, the event's step and phase, and a tag carried in the payload.
struct Seen {
  std::string who;
  Step step;
  Phase phase;
  Tag tag;
  friend bool operator==(const Seen&, const Seen&) = default;
};

void PrintTo(const Seen& s, std::ostream* os) {
  *os << "{" << s.who << ", step " << s.step << ", phase " << static_cast<int>(s.phase) << ", tag "
      << s.tag << "}";
}

// A test process: logs every Tagged it receives (the tag is Tagged::value) into a
// shared log, runs an optional start hook and an optional per-event hook.
class Probe final : public Process {
 public:
  Probe(std::string name, std::vector<Seen>* log) : name_(std::move(name)), log_(log) {}

  std::string name() const override { return name_; }
  void start(Kernel& kernel) override {
    ++starts;
    if (on_start) on_start(kernel);
  }
  void handle(const Event& event, Kernel& kernel) override {
    // The clock shows the event being delivered.
    EXPECT_EQ(kernel.now(), event.key.step);
    EXPECT_EQ(kernel.phase(), event.key.phase);
    Tag tag = 0;
    if (const auto* s = event.as<Tagged>()) tag = s->value;
    if (event.as<Tick>() != nullptr) tag = 1000;
    log_->push_back(Seen{name_, event.key.step, static_cast<Phase>(event.key.phase), tag});
    if (on_event) on_event(event, kernel);
  }
  void finish(Kernel& kernel) override {
    ++finishes;
    failure_seen = kernel.failure();
  }

  ProcessId id = kBroadcast;
  int starts = 0;
  int finishes = 0;
  std::string failure_seen;
  std::function<void(Kernel&)> on_start;
  std::function<void(const Event&, Kernel&)> on_event;

 private:
  std::string name_;
  std::vector<Seen>* log_;
};

Tagged tag(Tag t) {
  return Tagged{0, t};
}

TEST(Kernel, DeliversInKeyOrderWhateverTheSchedulingOrder) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe p("p", &log);
  p.id = kernel.add(p);
  p.on_start = [&](Kernel& k) {
    k.send(p.id, p.id, 2, Phase::fifth, tag(1));
    k.send(p.id, p.id, 0, Phase::sixth, tag(2));
    k.send(p.id, p.id, 1, Phase::first, tag(3));
    k.send(p.id, p.id, 0, Phase::first, tag(4));
    k.send(p.id, p.id, 1, Phase::fourth, tag(5));
    k.send(p.id, p.id, 0, Phase::third, tag(6));
    k.send(p.id, p.id, 9, Phase::second, tag(7));
  };
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"p", 0, Phase::first, 4}, Seen{"p", 0, Phase::third, 6},
                               Seen{"p", 0, Phase::sixth, 2}, Seen{"p", 1, Phase::first, 3},
                               Seen{"p", 1, Phase::fourth, 5}, Seen{"p", 2, Phase::fifth, 1},
                               Seen{"p", 9, Phase::second, 7}));
  EXPECT_EQ(kernel.delivered(), 7u);
  EXPECT_TRUE(kernel.failure().empty());
  EXPECT_EQ(p.starts, 1);
  EXPECT_EQ(p.finishes, 1);
}

TEST(Kernel, SendsBeforeRunAreDeliveredToo) {
  std::vector<Seen> log;
  Kernel kernel(5);
  Probe p("p", &log);
  p.id = kernel.add(p);
  kernel.send(p.id, p.id, 3, Phase::fifth, tag(1));
  kernel.send(p.id, p.id, 1, Phase::fifth, tag(2));
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"p", 1, Phase::fifth, 2}, Seen{"p", 3, Phase::fifth, 1}));
}

TEST(Kernel, SameStepAndPhaseIsFifoBySchedulingOrder) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe p("p", &log);
  p.id = kernel.add(p);
  p.on_start = [&](Kernel& k) {
    for (Tag t = 1; t <= 5; ++t) k.send(p.id, p.id, 4, Phase::fifth, tag(t));
  };
  // While tag 1 is delivered, two more events join the same (step, phase): they come after the
  // ones already queued, in the order they were scheduled.
  p.on_event = [&](const Event& e, Kernel& k) {
    const auto* s = e.as<Tagged>();
    if (s != nullptr && s->value == 1) {
      k.send(p.id, p.id, 4, Phase::fifth, tag(6));
      k.send(p.id, p.id, 4, Phase::fifth, tag(7));
    }
  };
  kernel.run();
  std::vector<Tag> tags;
  for (const Seen& s : log) tags.push_back(s.tag);
  EXPECT_THAT(tags, ElementsAre(1, 2, 3, 4, 5, 6, 7));
}

TEST(Kernel, EventKeyOrdersLexicographically) {
  const EventKey a{1, 6, 9};
  const EventKey b{2, 1, 0};
  const EventKey c{2, 2, 0};
  const EventKey d{2, 2, 1};
  EXPECT_TRUE(a < b);
  EXPECT_TRUE(b < c);
  EXPECT_TRUE(c < d);
  EXPECT_FALSE(d < c);
  EXPECT_FALSE(c < c);
}

TEST(Kernel, BroadcastReachesSubscribersInSubscriptionOrder) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log), b("b", &log), c("c", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  c.id = kernel.add(c);
  // Subscribed in the order c, a; b is not subscribed to Tagged, only to Tick.
  kernel.subscribe<Tagged>(c.id);
  kernel.subscribe<Tagged>(a.id);
  kernel.subscribe<Tick>(b.id);
  a.on_start = [&](Kernel& k) { k.publish(a.id, 1, Phase::fifth, tag(42)); };
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"c", 1, Phase::fifth, 42}, Seen{"a", 1, Phase::fifth, 42}));
  // One event delivered, to two subscribers.
  EXPECT_EQ(kernel.delivered(), 1u);
}

TEST(Kernel, BroadcastOfAnUnsubscribedTypeReachesNobody) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log);
  a.id = kernel.add(a);
  kernel.subscribe<Tagged>(a.id);
  kernel.publish(a.id, 0, Phase::sixth, Tick{});
  kernel.run();
  EXPECT_THAT(log, IsEmpty());
}

TEST(Kernel, StartsProcessesInTheOrderTheyWereAdded) {
  std::vector<Seen> log;
  std::vector<std::string> started;
  Kernel kernel(1);
  Probe a("a", &log), b("b", &log), c("c", &log);
  c.id = kernel.add(c);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  for (Probe* p : {&a, &b, &c})
    p->on_start = [&started, p](Kernel&) { started.push_back(p->name()); };
  kernel.run();
  EXPECT_THAT(started, ElementsAre("c", "a", "b"));
  EXPECT_EQ(c.id, 0);
  EXPECT_EQ(a.id, 1);
  EXPECT_EQ(b.id, 2);
}

TEST(Kernel, TargetedSendReachesOnlyItsTarget) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log), b("b", &log), c("c", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  c.id = kernel.add(c);
  // a and c subscribe to the type; the targeted event goes to b alone, subscribed or not.
  kernel.subscribe<Tagged>(a.id);
  kernel.subscribe<Tagged>(c.id);
  a.on_start = [&](Kernel& k) { k.send(a.id, b.id, 0, Phase::fifth, tag(7)); };
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"b", 0, Phase::fifth, 7}));
}

TEST(Kernel, EventSourceAndTargetAreKept) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log), b("b", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  kernel.subscribe<Tagged>(b.id);
  std::vector<std::pair<ProcessId, ProcessId>> ends;
  b.on_event = [&](const Event& e, Kernel&) { ends.emplace_back(e.source, e.target); };
  a.on_start = [&](Kernel& k) {
    k.send(a.id, b.id, 0, Phase::fifth, tag(1));
    k.publish(a.id, 1, Phase::fifth, tag(2));
  };
  kernel.run();
  EXPECT_THAT(ends, ElementsAre(std::pair{a.id, b.id}, std::pair{a.id, kBroadcast}));
}

TEST(Kernel, SendToAnUnknownProcessThrows) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log);
  a.id = kernel.add(a);
  EXPECT_THROW(kernel.send(a.id, 5, 0, Phase::fifth, tag(1)), std::logic_error);
  EXPECT_THROW(kernel.send(a.id, -2, 0, Phase::fifth, tag(1)), std::logic_error);
}

TEST(Kernel, EventsAtOrPastTheEndStepAreNeverDelivered) {
  std::vector<Seen> log;
  Kernel kernel(5);
  Probe p("p", &log);
  p.id = kernel.add(p);
  // A self-rescheduling timer, as the processes use: it runs at steps 0..4 and then stops.
  p.on_start = [&](Kernel& k) {
    k.send(p.id, p.id, 0, Phase::sixth, Tick{});
    k.send(p.id, p.id, 5, Phase::first, tag(1));    // == end_step
    k.send(p.id, p.id, 100, Phase::first, tag(2));  // far past it
  };
  p.on_event = [&](const Event& e, Kernel& k) {
    k.send(p.id, p.id, e.key.step + 1, Phase::sixth, Tick{});
  };
  kernel.run();
  std::vector<Step> steps;
  for (const Seen& s : log) {
    EXPECT_EQ(s.tag, 1000u) << "an event past the end was delivered";
    steps.push_back(s.step);
  }
  EXPECT_THAT(steps, ElementsAre(0, 1, 2, 3, 4));
  EXPECT_EQ(kernel.delivered(), 5u);
  EXPECT_EQ(kernel.end_step(), 5);
}

TEST(Kernel, ZeroEndStepDeliversNothingButStartsAndFinishes) {
  std::vector<Seen> log;
  Kernel kernel(0);
  Probe p("p", &log);
  p.id = kernel.add(p);
  p.on_start = [&](Kernel& k) { k.send(p.id, p.id, 0, Phase::first, tag(1)); };
  kernel.run();
  EXPECT_THAT(log, IsEmpty());
  EXPECT_EQ(p.starts, 1);
  EXPECT_EQ(p.finishes, 1);
}

TEST(Kernel, SchedulingBeforeTheCurrentKeyThrows) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe p("p", &log);
  p.id = kernel.add(p);
  int earlier_phase = 0, earlier_step = 0, same_phase_ok = 0, later_ok = 0;
  p.on_start = [&](Kernel& k) { k.send(p.id, p.id, 3, Phase::fourth, tag(1)); };
  p.on_event = [&](const Event& e, Kernel& k) {
    const auto* s = e.as<Tagged>();
    if (s == nullptr || s->value != 1) return;
    try {
      k.send(p.id, p.id, 3, Phase::third, tag(9));
    } catch (const std::logic_error&) {
      ++earlier_phase;
    }
    try {
      k.send(p.id, p.id, 2, Phase::sixth, tag(9));
    } catch (const std::logic_error&) {
      ++earlier_step;
    }
    try {
      k.publish(p.id, 0, Phase::first, tag(9));
    } catch (const std::logic_error&) {
      ++earlier_step;
    }
    // The same (step, phase) and anything later are fine.
    k.send(p.id, p.id, 3, Phase::fourth, tag(2));
    ++same_phase_ok;
    k.send(p.id, p.id, 3, Phase::fifth, tag(3));
    k.send(p.id, p.id, 4, Phase::first, tag(4));
    ++later_ok;
  };
  kernel.run();
  EXPECT_EQ(earlier_phase, 1);
  EXPECT_EQ(earlier_step, 2);
  EXPECT_EQ(same_phase_ok, 1);
  EXPECT_EQ(later_ok, 1);
  std::vector<Tag> tags;
  for (const Seen& s : log) tags.push_back(s.tag);
  // No rejected event (tag 9) was queued.
  EXPECT_THAT(tags, ElementsAre(1, 2, 3, 4));
}

TEST(Kernel, TimeTravelEscapingAHandlerFailsTheRun) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe p("p", &log);
  p.id = kernel.add(p);
  p.on_start = [&](Kernel& k) { k.send(p.id, p.id, 3, Phase::fifth, tag(1)); };
  p.on_event = [&](const Event&, Kernel& k) { k.send(p.id, p.id, 1, Phase::fifth, tag(2)); };
  EXPECT_THROW(kernel.run(), std::logic_error);
  EXPECT_FALSE(kernel.failure().empty());
  EXPECT_EQ(p.finishes, 1);
}

TEST(Kernel, TwoKernelsSideBySideAreIndependent) {
  std::vector<Seen> log1, log2;
  Kernel k1(3);
  Kernel k2(6);
  Probe a("a", &log1);
  Probe b("b", &log2);
  a.id = k1.add(a);
  b.id = k2.add(b);
  EXPECT_EQ(a.id, 0);
  EXPECT_EQ(b.id, 0);
  k1.subscribe<Tagged>(a.id);
  // Both kernels get events before either runs; each timer runs to its own kernel's end.
  auto timer = [](Probe& p) {
    return [&p](const Event& e, Kernel& k) {
      k.publish(p.id, e.key.step + 1, Phase::fifth, Tagged{e.key.step + 1, 0});
    };
  };
  a.on_event = timer(a);
  b.on_event = [&](const Event& e, Kernel& k) {
    k.send(b.id, b.id, e.key.step + 1, Phase::sixth, Tick{});
  };
  k1.publish(a.id, 0, Phase::fifth, tag(0));
  k2.send(b.id, b.id, 0, Phase::sixth, Tick{});
  k1.run();
  EXPECT_EQ(k1.delivered(), 3u);
  EXPECT_EQ(k2.delivered(), 0u);
  EXPECT_THAT(log2, IsEmpty());
  k2.run();
  EXPECT_EQ(k1.delivered(), 3u);
  EXPECT_EQ(k2.delivered(), 6u);
  ASSERT_EQ(log1.size(), 3u);
  ASSERT_EQ(log2.size(), 6u);
  for (const Seen& s : log1) EXPECT_EQ(s.who, "a");
  for (const Seen& s : log2) EXPECT_EQ(s.who, "b");
  EXPECT_EQ(log1.back().step, 2);
  EXPECT_EQ(log2.back().step, 5);
  EXPECT_EQ(a.finishes, 1);
  EXPECT_EQ(b.finishes, 1);
}

TEST(Kernel, ThrowingHandlerFinishesEveryProcessAndPropagates) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe a("a", &log), b("b", &log), c("c", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  c.id = kernel.add(c);
  a.on_start = [&](Kernel& k) {
    for (Step s = 0; s < 10; ++s) k.send(a.id, b.id, s, Phase::fifth, tag(static_cast<Tag>(s)));
  };
  b.on_event = [](const Event& e, Kernel&) {
    if (e.key.step == 2) throw std::runtime_error("boom at step 2");
  };
  try {
    kernel.run();
    FAIL() << "run() returned normally";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "boom at step 2");
  }
  EXPECT_EQ(kernel.failure(), "boom at step 2");
  for (const Probe* p : {&a, &b, &c}) {
    EXPECT_EQ(p->starts, 1) << p->name();
    EXPECT_EQ(p->finishes, 1) << p->name();
    // finish() already sees the failure.
    EXPECT_EQ(p->failure_seen, "boom at step 2") << p->name();
  }
  // Nothing after the failing event was delivered.
  EXPECT_THAT(log, ElementsAre(Seen{"b", 0, Phase::fifth, 0}, Seen{"b", 1, Phase::fifth, 1},
                               Seen{"b", 2, Phase::fifth, 2}));
}

TEST(Kernel, AnExceptionOfAnyTypeStillFinishesEveryProcess) {
  std::vector<Seen> log;
  Kernel kernel(4);
  Probe a("a", &log), b("b", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  a.on_start = [&](Kernel& k) { k.send(a.id, b.id, 1, Phase::fifth, tag(1)); };
  b.on_event = [](const Event&, Kernel&) { throw 42; };
  try {
    kernel.run();
    FAIL() << "run() returned normally";
  } catch (int thrown) {
    EXPECT_EQ(thrown, 42);
  }
  EXPECT_EQ(kernel.failure(), "unknown error (not a std::exception)");
  for (const Probe* p : {&a, &b}) {
    EXPECT_EQ(p->finishes, 1) << p->name();
    EXPECT_EQ(p->failure_seen, kernel.failure()) << p->name();
  }
}

TEST(Kernel, NormalRunFinishesEveryProcessOnceWithNoFailure) {
  std::vector<Seen> log;
  Kernel kernel(2);
  Probe a("a", &log), b("b", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  kernel.subscribe<Tagged>(a.id);
  kernel.subscribe<Tagged>(b.id);
  kernel.publish(a.id, 1, Phase::fifth, tag(3));
  kernel.run();
  EXPECT_TRUE(kernel.failure().empty());
  for (const Probe* p : {&a, &b}) {
    EXPECT_EQ(p->finishes, 1);
    EXPECT_TRUE(p->failure_seen.empty());
  }
  EXPECT_EQ(log.size(), 2u);
}

TEST(Kernel, ThrowingStartStillFinishesEveryProcess) {
  std::vector<Seen> log;
  Kernel kernel(5);
  Probe a("a", &log), b("b", &log), c("c", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  c.id = kernel.add(c);
  b.on_start = [](Kernel&) { throw std::runtime_error("b cannot start"); };
  EXPECT_THROW(kernel.run(), std::runtime_error);
  EXPECT_EQ(kernel.failure(), "b cannot start");
  for (const Probe* p : {&a, &b, &c}) {
    EXPECT_EQ(p->finishes, 1) << p->name();
    EXPECT_EQ(p->failure_seen, "b cannot start") << p->name();
  }
  EXPECT_EQ(c.starts, 0);
  EXPECT_THAT(log, IsEmpty());
}

// Counts its copies, so a test can see that a payload travels by moves alone.
struct Counted {
  static inline int copies = 0;
  Counted() = default;
  Counted(const Counted&) { ++copies; }
  Counted(Counted&&) noexcept = default;
  Counted& operator=(const Counted&) {
    ++copies;
    return *this;
  }
  Counted& operator=(Counted&&) noexcept = default;
};

TEST(Kernel, PayloadsAreMovedThroughTheQueueNeverCopied) {
  std::vector<Seen> log;
  Kernel kernel(5);
  Probe a("a", &log);
  a.id = kernel.add(a);
  kernel.subscribe<Counted>(a.id);
  int received = 0;
  a.on_event = [&](const Event& e, Kernel&) { received += e.as<Counted>() != nullptr ? 1 : 0; };
  Counted::copies = 0;
  for (Step k = 4; k >= 0; --k) kernel.publish(a.id, k, Phase::first, Counted{});
  kernel.run();
  EXPECT_EQ(received, 5);
  EXPECT_EQ(Counted::copies, 0);
}

TEST(Kernel, SubscribersOfOneTypeDoNotSeeAnother) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log), b("b", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  kernel.subscribe<Tagged>(a.id);
  kernel.subscribe<Tick>(b.id);
  kernel.publish(a.id, 0, Phase::first, tag(7));
  kernel.publish(a.id, 1, Phase::first, Tick{});
  kernel.publish(a.id, 2, Phase::first, std::string("nobody listens"));
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"a", 0, Phase::first, 7}, Seen{"b", 1, Phase::first, 1000}));
  EXPECT_EQ(kernel.delivered(), 3u);
}

}  // namespace
}  // namespace jamsim
