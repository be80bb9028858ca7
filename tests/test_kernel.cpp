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

// What a process saw: its name, the event's step and phase, and a tag carried in the payload.
struct Seen {
  std::string who;
  Step step;
  Phase phase;
  Mask tag;
  friend bool operator==(const Seen&, const Seen&) = default;
};

void PrintTo(const Seen& s, std::ostream* os) {
  *os << "{" << s.who << ", step " << s.step << ", phase " << static_cast<int>(s.phase) << ", tag "
      << s.tag << "}";
}

// A test process: logs every LinksSettled it receives (the tag is LinksSettled::active) into a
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
    Mask tag = 0;
    if (const auto* s = std::get_if<LinksSettled>(&event.payload)) tag = s->active;
    if (const auto* m = std::get_if<MeasureDue>(&event.payload)) {
      (void)m;
      tag = 1000;
    }
    log_->push_back(Seen{name_, event.key.step, event.key.phase, tag});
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

Payload tag(Mask t) {
  return LinksSettled{0, t};
}

TEST(Kernel, DeliversInKeyOrderWhateverTheSchedulingOrder) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe p("p", &log);
  p.id = kernel.add(p);
  p.on_start = [&](Kernel& k) {
    k.send(p.id, p.id, 2, Phase::settle, tag(1));
    k.send(p.id, p.id, 0, Phase::measure, tag(2));
    k.send(p.id, p.id, 1, Phase::attacker_decide, tag(3));
    k.send(p.id, p.id, 0, Phase::attacker_decide, tag(4));
    k.send(p.id, p.id, 1, Phase::defender_act, tag(5));
    k.send(p.id, p.id, 0, Phase::defender_decide, tag(6));
    k.send(p.id, p.id, 9, Phase::attacker_act, tag(7));
  };
  kernel.run();
  EXPECT_THAT(
      log,
      ElementsAre(Seen{"p", 0, Phase::attacker_decide, 4}, Seen{"p", 0, Phase::defender_decide, 6},
                  Seen{"p", 0, Phase::measure, 2}, Seen{"p", 1, Phase::attacker_decide, 3},
                  Seen{"p", 1, Phase::defender_act, 5}, Seen{"p", 2, Phase::settle, 1},
                  Seen{"p", 9, Phase::attacker_act, 7}));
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
  kernel.send(p.id, p.id, 3, Phase::settle, tag(1));
  kernel.send(p.id, p.id, 1, Phase::settle, tag(2));
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"p", 1, Phase::settle, 2}, Seen{"p", 3, Phase::settle, 1}));
}

TEST(Kernel, SameStepAndPhaseIsFifoBySchedulingOrder) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe p("p", &log);
  p.id = kernel.add(p);
  p.on_start = [&](Kernel& k) {
    for (Mask t = 1; t <= 5; ++t) k.send(p.id, p.id, 4, Phase::settle, tag(t));
  };
  // While tag 1 is delivered, two more events join the same (step, phase): they come after the
  // ones already queued, in the order they were scheduled.
  p.on_event = [&](const Event& e, Kernel& k) {
    const auto* s = std::get_if<LinksSettled>(&e.payload);
    if (s != nullptr && s->active == 1) {
      k.send(p.id, p.id, 4, Phase::settle, tag(6));
      k.send(p.id, p.id, 4, Phase::settle, tag(7));
    }
  };
  kernel.run();
  std::vector<Mask> tags;
  for (const Seen& s : log) tags.push_back(s.tag);
  EXPECT_THAT(tags, ElementsAre(1, 2, 3, 4, 5, 6, 7));
}

TEST(Kernel, EventKeyOrdersLexicographically) {
  const EventKey a{1, Phase::measure, 9};
  const EventKey b{2, Phase::attacker_decide, 0};
  const EventKey c{2, Phase::attacker_act, 0};
  const EventKey d{2, Phase::attacker_act, 1};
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
  // Subscribed in the order c, a; b is not subscribed to LinksSettled, only to MeasureDue.
  kernel.subscribe<LinksSettled>(c.id);
  kernel.subscribe<LinksSettled>(a.id);
  kernel.subscribe<MeasureDue>(b.id);
  a.on_start = [&](Kernel& k) { k.publish(a.id, 1, Phase::settle, tag(42)); };
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"c", 1, Phase::settle, 42}, Seen{"a", 1, Phase::settle, 42}));
  // One event delivered, to two subscribers.
  EXPECT_EQ(kernel.delivered(), 1u);
}

TEST(Kernel, BroadcastOfAnUnsubscribedTypeReachesNobody) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log);
  a.id = kernel.add(a);
  kernel.subscribe<LinksSettled>(a.id);
  kernel.publish(a.id, 0, Phase::measure, MeasureDue{});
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
  kernel.subscribe<LinksSettled>(a.id);
  kernel.subscribe<LinksSettled>(c.id);
  a.on_start = [&](Kernel& k) { k.send(a.id, b.id, 0, Phase::settle, tag(7)); };
  kernel.run();
  EXPECT_THAT(log, ElementsAre(Seen{"b", 0, Phase::settle, 7}));
}

TEST(Kernel, EventSourceAndTargetAreKept) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log), b("b", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  kernel.subscribe<LinksSettled>(b.id);
  std::vector<std::pair<ProcessId, ProcessId>> ends;
  b.on_event = [&](const Event& e, Kernel&) { ends.emplace_back(e.source, e.target); };
  a.on_start = [&](Kernel& k) {
    k.send(a.id, b.id, 0, Phase::settle, tag(1));
    k.publish(a.id, 1, Phase::settle, tag(2));
  };
  kernel.run();
  EXPECT_THAT(ends, ElementsAre(std::pair{a.id, b.id}, std::pair{a.id, kBroadcast}));
}

TEST(Kernel, SendToAnUnknownProcessThrows) {
  std::vector<Seen> log;
  Kernel kernel(3);
  Probe a("a", &log);
  a.id = kernel.add(a);
  EXPECT_THROW(kernel.send(a.id, 5, 0, Phase::settle, tag(1)), std::logic_error);
  EXPECT_THROW(kernel.send(a.id, -2, 0, Phase::settle, tag(1)), std::logic_error);
}

TEST(Kernel, EventsAtOrPastTheEndStepAreNeverDelivered) {
  std::vector<Seen> log;
  Kernel kernel(5);
  Probe p("p", &log);
  p.id = kernel.add(p);
  // A self-rescheduling timer, as the processes use: it runs at steps 0..4 and then stops.
  p.on_start = [&](Kernel& k) {
    k.send(p.id, p.id, 0, Phase::measure, MeasureDue{});
    k.send(p.id, p.id, 5, Phase::attacker_decide, tag(1));    // == end_step
    k.send(p.id, p.id, 100, Phase::attacker_decide, tag(2));  // far past it
  };
  p.on_event = [&](const Event& e, Kernel& k) {
    k.send(p.id, p.id, e.key.step + 1, Phase::measure, MeasureDue{});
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
  p.on_start = [&](Kernel& k) { k.send(p.id, p.id, 0, Phase::attacker_decide, tag(1)); };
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
  p.on_start = [&](Kernel& k) { k.send(p.id, p.id, 3, Phase::defender_act, tag(1)); };
  p.on_event = [&](const Event& e, Kernel& k) {
    const auto* s = std::get_if<LinksSettled>(&e.payload);
    if (s == nullptr || s->active != 1) return;
    try {
      k.send(p.id, p.id, 3, Phase::defender_decide, tag(9));
    } catch (const std::logic_error&) {
      ++earlier_phase;
    }
    try {
      k.send(p.id, p.id, 2, Phase::measure, tag(9));
    } catch (const std::logic_error&) {
      ++earlier_step;
    }
    try {
      k.publish(p.id, 0, Phase::attacker_decide, tag(9));
    } catch (const std::logic_error&) {
      ++earlier_step;
    }
    // The same (step, phase) and anything later are fine.
    k.send(p.id, p.id, 3, Phase::defender_act, tag(2));
    ++same_phase_ok;
    k.send(p.id, p.id, 3, Phase::settle, tag(3));
    k.send(p.id, p.id, 4, Phase::attacker_decide, tag(4));
    ++later_ok;
  };
  kernel.run();
  EXPECT_EQ(earlier_phase, 1);
  EXPECT_EQ(earlier_step, 2);
  EXPECT_EQ(same_phase_ok, 1);
  EXPECT_EQ(later_ok, 1);
  std::vector<Mask> tags;
  for (const Seen& s : log) tags.push_back(s.tag);
  // No rejected event (tag 9) was queued.
  EXPECT_THAT(tags, ElementsAre(1, 2, 3, 4));
}

TEST(Kernel, TimeTravelEscapingAHandlerFailsTheRun) {
  std::vector<Seen> log;
  Kernel kernel(10);
  Probe p("p", &log);
  p.id = kernel.add(p);
  p.on_start = [&](Kernel& k) { k.send(p.id, p.id, 3, Phase::settle, tag(1)); };
  p.on_event = [&](const Event&, Kernel& k) { k.send(p.id, p.id, 1, Phase::settle, tag(2)); };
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
  k1.subscribe<LinksSettled>(a.id);
  // Both kernels get events before either runs; each timer runs to its own kernel's end.
  auto timer = [](Probe& p) {
    return [&p](const Event& e, Kernel& k) {
      k.publish(p.id, e.key.step + 1, Phase::settle, LinksSettled{e.key.step + 1, 0});
    };
  };
  a.on_event = timer(a);
  b.on_event = [&](const Event& e, Kernel& k) {
    k.send(b.id, b.id, e.key.step + 1, Phase::measure, MeasureDue{});
  };
  k1.publish(a.id, 0, Phase::settle, tag(0));
  k2.send(b.id, b.id, 0, Phase::measure, MeasureDue{});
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
    for (Step s = 0; s < 10; ++s) k.send(a.id, b.id, s, Phase::settle, tag(static_cast<Mask>(s)));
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
  EXPECT_THAT(log, ElementsAre(Seen{"b", 0, Phase::settle, 0}, Seen{"b", 1, Phase::settle, 1},
                               Seen{"b", 2, Phase::settle, 2}));
}

TEST(Kernel, AnExceptionOfAnyTypeStillFinishesEveryProcess) {
  std::vector<Seen> log;
  Kernel kernel(4);
  Probe a("a", &log), b("b", &log);
  a.id = kernel.add(a);
  b.id = kernel.add(b);
  a.on_start = [&](Kernel& k) { k.send(a.id, b.id, 1, Phase::settle, tag(1)); };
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
  kernel.subscribe<LinksSettled>(a.id);
  kernel.subscribe<LinksSettled>(b.id);
  kernel.publish(a.id, 1, Phase::settle, tag(3));
  kernel.run();
  EXPECT_TRUE(kernel.failure().empty());
  for (const Probe* p : {&a, &b}) {
    EXPECT_EQ(p->finishes, 1);
    EXPECT_TRUE(p->failure_seen.empty());
  }
  EXPECT_EQ(log.size(), 2u);
}

}  // namespace
}  // namespace jamsim
