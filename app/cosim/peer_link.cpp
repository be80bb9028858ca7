#include "app/cosim/peer_link.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <algorithm>
#include <array>
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange unincluded

#include <boost/asio.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>
#include <variant>

#include "app/cosim/hello.hpp"
#include "app/cosim/line_link.hpp"
#include "app/cosim/listener.hpp"

namespace jamsim {

using namespace cosim;  // the transport's types and helpers (line_link.hpp, listener.hpp)

struct PeerHub::Impl {
  struct Expected {
    std::string role;
    std::string endpoint;
    double join_timeout = 0;
    double reply_timeout = 0;
    bool abort = true;
    std::string welcome;
    std::string token;  // empty: none needed
    std::unique_ptr<Link> link;
    Clock::time_point deadline{};
    bool resolved = false;
    PeerJoin result;
  };
  // A connection that has not said hello yet.
  struct Pending {
    explicit Pending(Socket s, std::size_t l) : socket(std::move(s)), listener(l) {}
    Socket socket;
    std::size_t listener;
    std::string buf;
    bool live = true;
  };

  // Declared first so it is destroyed last: sockets need it while they close.
  asio::io_context io;
  std::vector<Expected> expected;
  std::vector<Listener> listeners;
  std::vector<std::unique_ptr<Pending>> pending;
  std::vector<std::string> refused;  // connections turned away without blame on a peer
  bool accepting = false;

  void fail(Expected& e, const std::string& why) {
    if (e.resolved) return;
    e.resolved = true;
    e.result.joined = false;
    e.result.reason = peer_label(e.role) + ": " + why;
  }

  bool stop_now() const {
    bool all = true;
    for (const Expected& e : expected) {
      if (e.resolved && !e.result.joined && e.abort) return true;
      all = all && e.resolved;
    }
    return all;
  }

  void listen(std::size_t li) {
    Listener& l = listeners[li];
    try {
      l.open(io);
    } catch (const std::exception& err) {
      for (Expected& e : expected)
        if (e.endpoint == l.endpoint) fail(e, "cannot listen on " + l.endpoint + ": " + err.what());
    }
  }

  void accept(std::size_t li) {
    if (!accepting || !listeners[li].acceptor) return;
    listeners[li].acceptor->async_accept([this, li](const ErrorCode& ec, Socket socket) {
      if (!accepting) return;
      if (!ec) {
        if (listeners[li].tcp) {
          const int one = 1;
          ::setsockopt(socket.native_handle(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        }
        pending.push_back(std::make_unique<Pending>(std::move(socket), li));
        read_hello(pending.size() - 1);
      }
      if (ec != asio::error::operation_aborted) accept(li);
    });
  }

  void read_hello(std::size_t pi) {
    const auto chunk = std::make_shared<std::array<char, kChunk>>();
    pending[pi]->socket.async_read_some(asio::buffer(*chunk), [this, pi, chunk](const ErrorCode& ec,
                                                                                std::size_t n) {
      Pending& p = *pending[pi];
      if (!p.live || !accepting) return;
      if (ec) {
        refuse(p, nullptr,
               ec == asio::error::eof ? "a connection closed before saying hello"
                                      : "a connection failed before its hello: " + ec.message());
        return;
      }
      p.buf.append(chunk->data(), n);
      if (auto line = take_line(p.buf)) {
        hello(p, *line);
      } else if (p.buf.size() > kMaxPeerLine) {
        refuse(p, only_role_at(p.listener), "hello: " + kLineTooLong);
      } else {
        read_hello(pi);
      }
    });
  }

  // The peers expected at a listener's endpoint, as their joins stand, for the hello's checks.
  std::vector<Expected*> seated_at(std::size_t li, std::vector<HelloSeat>& seats) {
    std::vector<Expected*> who;
    for (Expected& e : expected) {
      if (e.endpoint != listeners[li].endpoint) continue;
      const HelloSeat::State state = !e.resolved       ? HelloSeat::State::waiting
                                     : e.result.joined ? HelloSeat::State::joined
                                                       : HelloSeat::State::failed;
      seats.push_back(HelloSeat{e.role, e.token, state});
      who.push_back(&e);
    }
    return who;
  }

  // The peer a connection must be when its endpoint serves a single pending peer.
  Expected* only_role_at(std::size_t li) {
    std::vector<HelloSeat> seats;
    const std::vector<Expected*> who = seated_at(li, seats);
    const std::optional<std::size_t> only = only_waiting(seats);
    return only ? who[*only] : nullptr;
  }

  // Turns a connection away; blames `who` (its join fails) when the connection is known to be it.
  void refuse(Pending& p, Expected* who, const std::string& why) {
    p.live = false;
    write_now(p.socket, error_line(why));
    close_socket(p.socket);
    if (who != nullptr)
      fail(*who, why);
    else
      refused.push_back(why + " (at " + listeners[p.listener].endpoint + ")");
  }

  // Admits the peer a connection's first line names (app/cosim/hello.hpp), or turns it away.
  void hello(Pending& p, const std::string& line) {
    std::vector<HelloSeat> seats;
    const std::vector<Expected*> who = seated_at(p.listener, seats);
    const HelloOutcome outcome = parse_hello(line, listeners[p.listener].endpoint, seats);
    if (const auto* no = std::get_if<HelloRefusal>(&outcome)) {
      refuse(p, no->blamed ? who[*no->blamed] : nullptr, no->message);
      return;
    }
    const Hello& h = std::get<Hello>(outcome);
    Expected& e = *who[h.seat];
    p.live = false;
    e.resolved = true;
    e.result.joined = true;
    e.result.name = h.name;
    e.result.protocol = h.protocol;
    e.link->adopt(std::move(p.socket), std::move(p.buf));
  }

  // The welcome in the protocol version the peer's hello named.
  static std::string welcome_for(const Expected& e) {
    if (e.result.protocol == kProtocolVersion) return e.welcome;
    Json w = Json::parse(e.welcome);
    w["protocol"] = e.result.protocol;
    return w.dump();
  }

  void join() {
    const Clock::time_point start = Clock::now();
    for (Expected& e : expected) e.deadline = start + timeout_duration(e.join_timeout);
    accepting = true;
    for (std::size_t li = 0; li < listeners.size(); ++li) {
      listen(li);
      accept(li);
    }
    while (!stop_now()) {
      Clock::time_point next = Clock::time_point::max();
      for (const Expected& e : expected)
        if (!e.resolved) next = std::min(next, e.deadline);
      if (Clock::now() >= next) {
        for (Expected& e : expected) {
          if (e.resolved || Clock::now() < e.deadline) continue;
          std::string why = "did not join within " + seconds_text(e.join_timeout) +
                            " (join_timeout) at " + e.endpoint;
          if (!refused.empty()) why += "; turned away there: " + refused.back();
          fail(e, why);
        }
        continue;
      }
      if (io.stopped()) io.restart();
      // Nothing to wait on (every listener failed): sleep rather than spin to the deadline.
      if (io.run_one_until(next) == 0 && io.stopped())
        std::this_thread::sleep_until(std::min(next, Clock::now() + std::chrono::milliseconds(10)));
    }
    accepting = false;
    for (Listener& l : listeners) l.stop_accepting();
    for (auto& p : pending)
      if (p->live) {
        p->live = false;
        write_now(p->socket, error_line("the run did not admit this connection"));
        close_socket(p->socket);
      }
    io.restart();
    io.poll();
    for (Expected& e : expected)
      if (!e.resolved) fail(e, "not admitted: the join stopped when another peer failed");
    if (stop_now() && std::any_of(expected.begin(), expected.end(),
                                  [](const Expected& e) { return !e.result.joined && e.abort; }))
      return;
    for (Expected& e : expected) {
      if (!e.result.joined) continue;
      try {
        e.link->send_line(welcome_for(e), deadline_after(e.reply_timeout));
      } catch (const PeerError& err) {
        e.result.joined = false;
        e.result.reason = err.what();
      }
    }
  }
};

PeerHub::PeerHub() : impl_(std::make_unique<Impl>()) {}

PeerHub::~PeerHub() {
  try {
    shutdown("");
  } catch (...) {
    // Closing is best effort; a destructor must not throw.
  }
}

PeerChannel& PeerHub::expect(const std::string& role, const std::string& endpoint,
                             double join_timeout, double reply_timeout, bool abort_on_failure,
                             std::string welcome, std::string token) {
  Impl::Expected e;
  e.role = role;
  e.endpoint = endpoint;
  e.join_timeout = join_timeout;
  e.reply_timeout = reply_timeout;
  e.abort = abort_on_failure;
  e.welcome = std::move(welcome);
  e.token = std::move(token);
  e.link = std::make_unique<Link>(impl_->io, role);
  PeerChannel& channel = *e.link;
  impl_->expected.push_back(std::move(e));
  const bool known = std::any_of(impl_->listeners.begin(), impl_->listeners.end(),
                                 [&](const Listener& l) { return l.endpoint == endpoint; });
  if (!known) impl_->listeners.push_back(Listener{endpoint, std::nullopt, false, ""});
  return channel;
}

void PeerHub::join() {
  impl_->join();
}

const PeerJoin& PeerHub::result(const std::string& role) const {
  for (const Impl::Expected& e : impl_->expected)
    if (e.role == role) return e.result;
  throw std::logic_error("no peer " + role + " is expected");
}

void PeerHub::shutdown(const std::string& last_line) {
  for (Impl::Expected& e : impl_->expected) e.link->close("the run ended", last_line);
  impl_->accepting = false;
  for (Listener& l : impl_->listeners) l.close();
  for (auto& p : impl_->pending)
    if (p->live) {
      p->live = false;
      close_socket(p->socket);
    }
  impl_->io.restart();
  impl_->io.poll();
}

}  // namespace jamsim
