// The co-simulation's transport (internal to app/cosim): one peer's connection as a PeerChannel of
// JSON lines (framing.hpp) over Boost.Asio, every wait bounded by a deadline, lines capped at
// kMaxPeerLine, a partial line kept across a timeout so the stream stays in step.
#pragma once

#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange unincluded

#include <boost/asio.hpp>
#include <nlohmann/json.hpp>

#include "app/cosim/framing.hpp"
#include "app/cosim/peer_link.hpp"
#include "players/strategies/external_strategy.hpp"
#include "players/strategies/peer_channel.hpp"

namespace jamsim::cosim {

namespace asio = boost::asio;
using Proto = asio::generic::stream_protocol;
using Socket = Proto::socket;
using Acceptor = asio::basic_socket_acceptor<Proto>;
using Clock = PeerChannel::Clock;
using Json = nlohmann::ordered_json;
using ErrorCode = boost::system::error_code;

inline constexpr std::size_t kChunk = 64 * 1024;

inline std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// One asynchronous operation's outcome. Shared with its handler, so a handler that runs late
// (after a cancel) never writes into a dead frame.
struct Op {
  bool done = false;
  ErrorCode ec;
  std::size_t bytes = 0;
};

// Runs handlers until the operation is done or the deadline passes; true when done.
inline bool run_until(asio::io_context& io, const Op& op, Clock::time_point deadline) {
  while (!op.done) {
    if (Clock::now() >= deadline) return false;
    if (io.stopped()) io.restart();
    if (io.run_one_until(deadline) == 0 && io.stopped() && !op.done && Clock::now() < deadline)
      return false;  // nothing left to run: the operation cannot finish
  }
  return true;
}

// Writes what it can without waiting: for the last word to a peer that may not be reading.
inline void write_now(Socket& socket, const std::string& line) {
  if (line.empty()) return;
  const std::string data = line + "\n";
  ErrorCode ec;
  socket.non_blocking(true, ec);
  std::size_t at = 0;
  while (!ec && at < data.size())
    at += socket.write_some(asio::buffer(data.data() + at, data.size() - at), ec);
}

inline void close_socket(Socket& socket) {
  ErrorCode ec;
  socket.shutdown(asio::socket_base::shutdown_both, ec);
  socket.close(ec);
}

class Link final : public PeerChannel {
 public:
  Link(asio::io_context& io, std::string role) : io_(io), role_(std::move(role)) {}
  ~Link() override {
    if (socket_) close_socket(*socket_);
  }

  const std::string& role() const override { return role_; }
  bool open() const override { return socket_.has_value(); }
  const std::string& closed_reason() const override { return reason_; }

  void adopt(Socket socket, std::string buffered) {
    socket_.emplace(std::move(socket));
    inbuf_ = std::move(buffered);
    reason_.clear();
  }

  void send_line(const std::string& line, Clock::time_point deadline) override {
    if (!socket_) throw PeerError(label() + ": not connected: " + reason_, true);
    const auto op = std::make_shared<Op>();
    const auto data = std::make_shared<std::string>(line + "\n");
    asio::async_write(*socket_, asio::buffer(*data),
                      [op, data](const ErrorCode& ec, std::size_t n) {
                        op->done = true;
                        op->ec = ec;
                        op->bytes = n;
                      });
    if (!run_until(io_, *op, deadline)) {
      // Part of the line may be out: unless the write just made it, the stream is out of step.
      if (!abandon(*op) || op->ec)
        broken(label() + ": timed out writing to the peer (it is not reading)");
    }
    if (op->ec) broken(label() + ": cannot write to the peer: " + op->ec.message());
  }

  std::string receive_line(Clock::time_point deadline) override {
    for (;;) {
      if (auto line = take_line(inbuf_)) {
        if (line->size() > kMaxPeerLine) broken(label() + ": " + kLineTooLong);
        return std::move(*line);
      }
      if (inbuf_.size() > kMaxPeerLine) broken(label() + ": " + kLineTooLong);
      if (!socket_) throw PeerError(label() + ": not connected: " + reason_, true);
      const auto op = std::make_shared<Op>();
      const auto chunk = std::make_shared<std::array<char, kChunk>>();
      socket_->async_read_some(asio::buffer(*chunk),
                               [op, chunk](const ErrorCode& ec, std::size_t n) {
                                 op->done = true;
                                 op->ec = ec;
                                 op->bytes = n;
                               });
      if (!run_until(io_, *op, deadline)) {
        if (!abandon(*op))
          broken(label() + ": the connection could not be cancelled after a timeout");
        // Bytes that arrived as the read was cancelled are kept, and a line they complete is
        // still on time; otherwise whole lines only were consumed, so the stream stays in step
        // and a late reply can be read (and skipped) later.
        if (!op->ec) inbuf_.append(chunk->data(), op->bytes);
        if (inbuf_.find('\n') == std::string::npos || inbuf_.find('\n') > kMaxPeerLine)
          throw PeerError(label() + ": timed out: no reply within the reply_timeout", false);
        continue;
      }
      if (op->ec == asio::error::eof) broken(label() + ": closed the connection");
      if (op->ec) broken(label() + ": the connection failed: " + op->ec.message());
      inbuf_.append(chunk->data(), op->bytes);
    }
  }

  void close(const std::string& reason, const std::string& last_line) override {
    if (!socket_) return;
    write_now(*socket_, last_line);
    close_socket(*socket_);
    socket_.reset();
    inbuf_.clear();
    reason_ = reason;
  }

 private:
  std::string label() const { return peer_label(role_); }

  [[noreturn]] void broken(const std::string& what) {
    close(what, error_line(what));
    throw PeerError(what, true);
  }

  // Cancels an operation past its deadline and lets its handler run, so nothing of it is left
  // pending (its outcome is then in `op`: it may have finished after all). False when even that
  // did not happen and the socket had to go.
  bool abandon(const Op& op) {
    ErrorCode ec;
    socket_->cancel(ec);
    if (run_until(io_, op, Clock::now() + std::chrono::seconds(1))) return true;
    close_socket(*socket_);
    run_until(io_, op, Clock::now() + std::chrono::seconds(1));
    return false;
  }

  asio::io_context& io_;
  std::string role_;
  std::optional<Socket> socket_;
  std::string inbuf_;
  std::string reason_ = "it never joined";
};

}  // namespace jamsim::cosim
