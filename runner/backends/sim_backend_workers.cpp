// Backend `sim`'s seeds in worker processes (`pab run --jobs`): fork, one
// message of doubles per seed over a pipe, read back in the parent as the
// seeds finish. The results equal one process's, bit for bit.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "backends/sim_backend.hpp"
#include "common/write_all.hpp"
#include "backends/sim_seed_outcome.hpp"
#include "experiment.hpp"

namespace pab::runner {

namespace {

constexpr std::size_t kNumbers = sizeof(SimStepBackend::SeedOutcome::Numbers) / sizeof(double);
// 2^53: the integers up to it are exact in a double, and any real seed, count
// or width is far below it.
constexpr double kMaxExactIndex = 9007199254740992.0;

void appendRows(std::vector<double>& msg, const std::vector<std::vector<double>>& rows) {
  msg.push_back(static_cast<double>(rows.size()));
  for (const auto& r : rows) {
    msg.push_back(static_cast<double>(r.size()));
    msg.insert(msg.end(), r.begin(), r.end());
  }
}

}  // namespace

std::vector<double> encodeSeedOutcome(std::size_t seed, const SimStepBackend::SeedOutcome& outcome) {
  std::vector<double> msg{static_cast<double>(seed)};
  const double* numbers = reinterpret_cast<const double*>(&outcome.n);
  msg.insert(msg.end(), numbers, numbers + kNumbers);
  appendRows(msg, outcome.log_rows);
  appendRows(msg, outcome.trace_rows);
  return msg;
}

std::size_t decodeSeedOutcome(const std::vector<double>& msg, SimStepBackend::SeedOutcome& outcome) {
  std::size_t at = 0;
  const auto take = [&](std::size_t count) {
    if (msg.size() - at < count) throw std::runtime_error("sim backend: a worker's message ends early");
    const std::size_t from = at;
    at += count;
    return msg.begin() + static_cast<std::ptrdiff_t>(from);
  };
  // A seed, count or width: casting a NaN, negative or too large double to
  // size_t is undefined, so such a value is refused before the cast (a count
  // past the message's end is take()'s to refuse).
  const auto index = [&] {
    const double v = *take(1);
    if (!(std::isfinite(v) && v >= 0.0 && v <= kMaxExactIndex && v == std::floor(v)))
      throw std::runtime_error("sim backend: a worker's message has a corrupt seed, count or width");
    return static_cast<std::size_t>(v);
  };
  const std::size_t seed = index();
  std::copy_n(take(kNumbers), kNumbers, reinterpret_cast<double*>(&outcome.n));
  for (auto* rows : {&outcome.log_rows, &outcome.trace_rows}) {
    rows->clear();
    const std::size_t count = index();
    for (std::size_t r = 0; r < count; ++r) {
      const std::size_t width = index();
      const auto first = take(width);
      rows->emplace_back(first, first + static_cast<std::ptrdiff_t>(width));
    }
  }
  if (at != msg.size()) throw std::runtime_error("sim backend: a worker's message has trailing values");
  return seed;
}

// Seeds k = j, j + J, ... in worker process j (fork: the simulator is
// single-threaded, so processes rather than threads). Each sends one message
// per seed over its pipe; the parent reports progress per finished seed.
void SimStepBackend::runSeedsInWorkers(const model::Model& model, int workers, const RunControl& control,
                                       std::vector<SeedOutcome>& outcomes, std::vector<bool>& have,
                                       std::uint64_t& done, std::uint64_t total) const {
  const Experiment& e = setup_->experiment;
  std::fflush(nullptr);  // nothing buffered may be written twice
  std::vector<pid_t> pids;
  std::vector<int> fds;
  for (int j = 0; j < workers; ++j) {
    int fd[2];
    if (::pipe(fd) != 0) throw std::runtime_error("sim backend: pipe failed");
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("sim backend: fork failed");
    if (pid == 0) {
      // The worker never returns into the parent's code (which owns the run
      // directory): every way out is _exit, an exception included.
      ::close(fd[0]);
      try {
        for (int k = j; k < e.seeds && !control.stopRequested(); k += workers) {
          const std::vector<double> msg = encodeSeedOutcome(static_cast<std::size_t>(k), runSeed(model, k, control, {}));
          const std::uint64_t count = msg.size();
          if (!pab::writeAll(fd[1], &count, sizeof count) || !pab::writeAll(fd[1], msg.data(), count * sizeof(double)))
            ::_exit(3);
        }
      } catch (const std::exception& ex) {
        std::fprintf(stderr, "pab: sim backend worker %d: %s\n", j, ex.what());
        ::_exit(3);
      } catch (...) {
        ::_exit(3);
      }
      ::close(fd[1]);
      ::_exit(0);
    }
    ::close(fd[1]);
    pids.push_back(pid);
    fds.push_back(fd[0]);
  }
  // Read whole messages as they come; a worker's EOF closes its slot.
  std::vector<std::vector<char>> buffers(fds.size());
  std::size_t open = fds.size();
  bool stop_forwarded = false;
  while (open > 0) {
    // A Ctrl-C at a terminal reaches the workers with us (one process
    // group); a SIGINT sent to our pid alone (kill, timeout, a harness) does
    // not: pass it on once, so they stop after their current step too.
    if (control.stopRequested() && !stop_forwarded) {
      for (const pid_t pid : pids) ::kill(pid, SIGINT);
      stop_forwarded = true;
    }
    std::vector<pollfd> polled;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < fds.size(); ++i)
      if (fds[i] >= 0) {
        polled.push_back({fds[i], POLLIN, 0});
        index.push_back(i);
      }
    if (::poll(polled.data(), polled.size(), 100) < 0) {  // ms: how soon a stop is passed on
      if (errno == EINTR) continue;
      throw std::runtime_error("sim backend: poll failed");
    }
    for (std::size_t p = 0; p < polled.size(); ++p) {
      if (!(polled[p].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const std::size_t i = index[p];
      char chunk[65536];
      const ssize_t n = ::read(fds[i], chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(fds[i]);
        fds[i] = -1;
        --open;
        continue;
      }
      std::vector<char>& b = buffers[i];
      b.insert(b.end(), chunk, chunk + n);
      while (b.size() >= sizeof(std::uint64_t)) {
        std::uint64_t count = 0;
        std::memcpy(&count, b.data(), sizeof count);
        const std::size_t bytes = sizeof count + count * sizeof(double);
        if (b.size() < bytes) break;
        std::vector<double> msg(count);
        std::memcpy(msg.data(), b.data() + sizeof count, count * sizeof(double));
        b.erase(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(bytes));
        SeedOutcome o;
        const std::size_t k = decodeSeedOutcome(msg, o);
        if (k >= outcomes.size()) throw std::runtime_error("sim backend: a worker sent an unknown seed");
        outcomes[k] = std::move(o);
        have[k] = true;
        done = std::min(total, done + static_cast<std::uint64_t>(outcomes[k].n.steps));
        if (control.progress) control.progress(done, total);
      }
    }
  }
  bool failed = false;
  for (const pid_t pid : pids) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    failed = failed || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
  }
  if (failed && !control.stopRequested()) throw std::runtime_error("sim backend: a seed worker failed");
}

}  // namespace pab::runner
