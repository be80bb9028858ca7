#include "app/study/mpi_executor.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/study/run_dispatcher.hpp"

namespace jamsim::study {

namespace {

constexpr int kToRoot = 1;    // a worker's request: ready, a row, or an error
constexpr int kToWorker = 2;  // rank 0's answer: a run id, or kStop
constexpr std::int64_t kStop = -1;
constexpr int kRequestsAtStart = 2;  // so a worker always has its next id while it runs one

enum class Kind : char { ready = 'R', row = 'W', error = 'E' };

// A worker's message: kind, status, run id, then the row (or the error's text).
std::string pack(Kind kind, RunStatus status, std::int64_t id, const std::string& text) {
  std::string m(2 + sizeof id, '\0');
  m[0] = static_cast<char>(kind);
  m[1] = static_cast<char>(status);
  std::memcpy(m.data() + 2, &id, sizeof id);
  return m + text;
}

struct Message {
  Kind kind = Kind::ready;
  RunStatus status = RunStatus::ok;
  std::int64_t id = 0;
  std::string text;
};

Message unpack(const std::string& m) {
  if (m.size() < 2 + sizeof(std::int64_t)) throw std::runtime_error("MPI: a truncated message");
  Message out;
  out.kind = static_cast<Kind>(m[0]);
  out.status = static_cast<RunStatus>(m[1]);
  std::memcpy(&out.id, m.data() + 2, sizeof out.id);
  out.text = m.substr(2 + sizeof out.id);
  return out;
}

// Waits for messages without spinning: OpenMPI's blocking calls poll a core at 100 %, which on
// a machine with a core per rank would take rank 0's core from its own runs. After each probe
// that finds nothing it sleeps, from 20 us growing to 1 ms while nothing comes, and starts small
// again after each message.
class Poller {
 public:
  bool probe(int source, int tag, MPI_Status& status) {
    int flag = 0;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag != 0) {
      pause_ = kShortest;
      return true;
    }
    return false;
  }
  void sleep() {
    std::this_thread::sleep_for(pause_);
    pause_ = std::min(pause_ * 2, kLongest);
  }

 private:
  static constexpr std::chrono::microseconds kShortest{20}, kLongest{1000};
  std::chrono::microseconds pause_ = kShortest;
};

std::string receive(const MPI_Status& status) {
  int size = 0;
  MPI_Get_count(&status, MPI_CHAR, &size);
  std::string m(static_cast<std::size_t>(size), '\0');
  MPI_Recv(m.data(), size, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return m;
}

void send_to_root(const std::string& m) {
  MPI_Send(m.data(), static_cast<int>(m.size()), MPI_CHAR, 0, kToRoot, MPI_COMM_WORLD);
}

void send_id(int worker, std::int64_t id) {
  MPI_Send(&id, 1, MPI_INT64_T, worker, kToWorker, MPI_COMM_WORLD);
}

struct Peer {
  std::int64_t given = 0, received = 0;
  bool stopped = false;
  bool done() const { return stopped && received == given + kRequestsAtStart; }
};

void take(const Message& m, int worker, RunDispatcher& root, ResultsWriter& out) {
  if (m.kind == Kind::ready) return;
  if (m.kind == Kind::error)
    throw std::runtime_error("MPI rank " + std::to_string(worker) + ", run " +
                             std::to_string(m.id) + ": " + m.text);
  out.write(m.text);
  root.written(m.status);
}

// Answers every worker's requests until each was told to stop and sent back every row. Errors
// (a row that cannot be written, a worker's error) stop the handing out, never the answering.
void serve_workers(const MpiSession& session, const MpiExecuteOptions& mpi, RunDispatcher& root,
                   ResultsWriter& out) {
  std::vector<Peer> peers(static_cast<std::size_t>(session.size()));
  int active = session.size() - 1;
  Poller poller;
  bool stop_told = false;
  while (active > 0) {
    MPI_Status status;
    if (!poller.probe(MPI_ANY_SOURCE, kToRoot, status)) {
      if (!stop_told && mpi.on_stop && root.stopping()) {
        stop_told = true;
        mpi.on_stop();
      }
      poller.sleep();
      continue;
    }
    const int worker = status.MPI_SOURCE;
    Peer& peer = peers[static_cast<std::size_t>(worker)];
    const std::string text = receive(status);
    ++peer.received;
    try {
      take(unpack(text), worker, root, out);
    } catch (...) {
      root.fail(std::current_exception());
    }
    if (!peer.stopped) {
      const auto id = root.claim();
      send_id(worker, id.value_or(kStop));
      if (id) ++peer.given;
      peer.stopped = !id;
    }
    if (peer.done()) --active;
  }
}

void run_locally(RunDispatcher& root, const RunSource& source, const RunFunction& run,
                 const ResultsLayout& layout, ResultsWriter& out) {
  try {
    while (const auto id = root.claim()) {
      const RunPoint point = source.at(*id);
      const RunResult result = run_guarded(run, point);
      out.write(format_row(layout, point, result));
      root.written(result.status);
    }
  } catch (...) {
    root.fail(std::current_exception());
  }
}

}  // namespace

Executor mpi_root_executor(const MpiSession& session, const MpiExecuteOptions& mpi) {
  return [&session, mpi](const NextId& next_id, const RunSource& source, const RunFunction& run,
                         const ResultsLayout& layout, ResultsWriter& out,
                         const ExecuteOptions& options) {
    RunDispatcher root(next_id, options);
    std::thread local;
    if (mpi.root_runs) local = std::thread([&] { run_locally(root, source, run, layout, out); });
    serve_workers(session, mpi, root, out);
    if (local.joinable()) local.join();
    return root.finish();
  };
}

ExecuteCounts mpi_serve(const MpiSession&, const RunSource& source, const RunFunction& run,
                        const ResultsLayout& layout) {
  for (int i = 0; i < kRequestsAtStart; ++i) send_to_root(pack(Kind::ready, {}, kStop, {}));
  std::deque<std::int64_t> ids;
  bool stopped = false;
  ExecuteCounts counts;
  Poller poller;
  for (;;) {
    MPI_Status status;
    // Takes the answers that came, waiting only when there is nothing to run.
    while (!stopped) {
      if (!poller.probe(0, kToWorker, status)) {
        if (!ids.empty()) break;
        poller.sleep();
        continue;
      }
      std::int64_t id = kStop;
      MPI_Recv(&id, 1, MPI_INT64_T, 0, kToWorker, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (id == kStop)
        stopped = true;
      else
        ids.push_back(id);
    }
    if (ids.empty()) return counts;
    const std::int64_t id = ids.front();
    ids.pop_front();
    std::string message;
    try {
      const RunPoint point = source.at(id);
      const RunResult result = run_guarded(run, point);
      message = pack(Kind::row, result.status, id, format_row(layout, point, result));
      ++(result.status == RunStatus::ok        ? counts.ok
         : result.status == RunStatus::invalid ? counts.invalid
                                               : counts.failed);
    } catch (const std::exception& e) {
      message = pack(Kind::error, RunStatus::failed, id, e.what());
    }
    send_to_root(message);
  }
}

void mpi_release_workers(const MpiSession& session) {
  for (int worker = 1; worker < session.size(); ++worker) {
    for (int i = 0; i < kRequestsAtStart; ++i) {
      MPI_Status status;
      MPI_Probe(worker, kToRoot, MPI_COMM_WORLD, &status);
      receive(status);
      if (i == 0) send_id(worker, kStop);
    }
  }
}

}  // namespace jamsim::study
