#include "orbita/compare/runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "orbita/compare/toml_text.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::compare {

namespace {

using Clock = std::chrono::steady_clock;

// The last non-empty line of the run's log (its error message when it failed).
std::string last_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

void write_run_toml(const std::filesystem::path& dir, const RunRequest& r, const RunOutcome& o,
                    int threads) {
  std::ofstream f(dir / "compare_run.toml");
  f << "# Written by orbita compare after the run of this directory.\n";
  f << "name = " << toml_string(r.name) << "\n";
  f << "status = " << toml_string(!o.ok ? "failed" : o.stopped ? "stopped" : "ok") << "\n";
  f << "exit_code = " << o.exit_code << "\n";
  f << "wall_seconds = " << toml_number(o.wall_seconds) << "\n";
  f << "threads = " << threads << "\n";
  f << "message = " << toml_string(o.message) << "\n";
  f << "overrides = [";
  for (std::size_t i = 0; i < r.overrides.size(); ++i)
    f << (i ? ", " : "") << toml_string(r.overrides[i]);
  f << "]\n";
}

struct Child {
  std::size_t index;
  Clock::time_point start;
  bool terminated = false, killed = false;
};

constexpr double kKillGrace = 30;  // seconds after SIGTERM

}  // namespace

Parallelism plan(int runs, int threads, int cores) {
  cores = std::max(1, cores);
  runs = std::max(1, runs);
  Parallelism p;
  if (threads > 0) {
    p.threads_each = threads;
    p.at_once = std::min(runs, std::max(1, cores / threads));
  } else {
    p.at_once = std::min(runs, cores);
    p.threads_each = std::max(1, cores / p.at_once);
  }
  return p;
}

std::vector<RunOutcome> run_all(const std::filesystem::path& exe,
                                const std::filesystem::path& scene,
                                const std::vector<RunRequest>& requests,
                                const std::filesystem::path& out_dir, Parallelism p,
                                std::FILE* log) {
  std::vector<RunOutcome> out(requests.size());
  std::map<pid_t, Child> running;
  std::size_t next = 0;
  double limit = p.timeout;  // seconds; 0 = none

  auto start_one = [&](std::size_t i) {
    const RunRequest& r = requests[i];
    const auto dir = out_dir / r.name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw FileError("compare: cannot create " + dir.string() + ": " + ec.message());
    // Everything the child needs is built before fork: after it only exec-safe calls.
    std::vector<std::string> args = {exe.string(),
                                     "run",
                                     scene.string(),
                                     "--out",
                                     dir.string(),
                                     "--threads",
                                     std::to_string(p.threads_each)};
    for (const auto& s : r.overrides) {
      args.push_back("--set");
      args.push_back(s);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log_path = (dir / "run.log").string();
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw FileError("compare: cannot write " + log_path + ": " + std::strerror(errno));
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fd);
      throw FileError(std::string("compare: cannot start a run: ") + std::strerror(errno));
    }
    if (pid == 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fd);
    running[pid] = {i, Clock::now(), false, false};
    if (log) fmt::print(log, "orbita compare: started {} ({} threads)\n", r.name, p.threads_each);
  };
  while (next < requests.size() || !running.empty()) {
    while (next < requests.size() && static_cast<int>(running.size()) < p.at_once)
      start_one(next++);
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw RunError(std::string("compare: waitpid: ") + std::strerror(errno));
    }
    if (pid == 0) {
      // None has ended: enforce the time limit, then look again shortly.
      for (auto& [cpid, c] : running) {
        const double age = std::chrono::duration<double>(Clock::now() - c.start).count();
        if (limit > 0 && age > limit && !c.terminated) {
          ::kill(cpid, SIGTERM);
          c.terminated = true;
          if (log)
            fmt::print(log, "orbita compare: {} stopped by the time limit ({:.0f} s)\n",
                       requests[c.index].name, limit);
        } else if (c.terminated && !c.killed && age > limit + kKillGrace) {
          ::kill(cpid, SIGKILL);
          c.killed = true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t i = it->second.index;
    const bool terminated = it->second.terminated;
    RunOutcome& o = out[i];
    o.wall_seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running.erase(it);
    const auto dir = out_dir / requests[i].name;
    if (WIFEXITED(status)) {
      o.exit_code = WEXITSTATUS(status);
      o.ok = o.exit_code == 0;
      if (o.exit_code == 127) o.message = "could not start " + exe.string();
    } else if (WIFSIGNALED(status)) {
      o.exit_code = 128 + WTERMSIG(status);
      o.message = std::string("killed by signal ") + std::to_string(WTERMSIG(status));
    }
    if (terminated) {
      o.stopped = true;
      if (o.ok) o.message = fmt::format("stopped by the time limit ({:.0f} s)", limit);
    }
    if (i == 0 && o.ok && !o.stopped && p.relative_timeout > 0) {
      const double relative = std::max(p.relative_floor, p.relative_timeout * o.wall_seconds);
      limit = limit > 0 ? std::min(limit, relative) : relative;
      if (log)
        fmt::print(log, "orbita compare: {} took {:.1f} s: the other runs stop after {:.0f} s\n",
                   requests[0].name, o.wall_seconds, limit);
    }
    if (!o.ok && o.message.empty()) o.message = last_line(dir / "run.log");
    write_run_toml(dir, requests[i], o, p.threads_each);
    if (log)
      fmt::print(log, "orbita compare: {} {} in {:.2f} s{}\n", requests[i].name,
                 o.ok ? "finished" : "FAILED", o.wall_seconds,
                 o.message.empty() ? "" : ": " + o.message);
  }
  return out;
}

}  // namespace orbita::compare
