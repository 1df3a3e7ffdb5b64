// Forks one child per case; the child calls cli_main with the case's argv and ends with _exit.
#include "runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "orbita/app/cli.hpp"
#include "orbita/test_support/scratch.hpp"

namespace orbita_fuzz {

namespace fs = std::filesystem;

CaseDir::CaseDir(fs::path p, std::function<void()> prepare)
    : path_(std::move(p)), prepare_(std::move(prepare)) {}

bool CaseDir::ready(std::string* why) {
  if (state_ == 0) {
    state_ = 1;
    try {
      fs::create_directories(path_);
      if (prepare_) prepare_();
    } catch (const std::exception& e) {
      state_ = 2;
      why_ = e.what();
    }
    prepare_ = nullptr;
  }
  if (why) *why = why_;
  return state_ == 1;
}

CaseDir::~CaseDir() {
  std::error_code ec;
  if (!keep_) fs::remove_all(path_, ec);
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::exit0:
      return "exit 0";
    case Verdict::exit1:
      return "exit 1";
    case Verdict::exit2:
      return "exit 2";
    case Verdict::signal:
      return "SIGNAL";
    case Verdict::hang:
      return "HANG";
    case Verdict::bad_exit:
      return "BAD EXIT CODE";
    case Verdict::no_message:
      return "NO MESSAGE";
    case Verdict::sanitizer:
      return "SANITIZER REPORT";
  }
  return "?";
}

bool is_failure(Verdict v) {
  return v != Verdict::exit0 && v != Verdict::exit1 && v != Verdict::exit2;
}

std::string tail_of(const fs::path& log, std::size_t lines) {
  std::ifstream in(log, std::ios::binary);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) {
    if (l.size() > 300) l = l.substr(0, 300) + "... (" + std::to_string(l.size()) + " chars)";
    all.push_back(l);
  }
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i)
    out += "      | " + all[i] + "\n";
  return out;
}

std::string shell_line(const std::string& exe, const std::vector<std::string>& args) {
  std::string out = exe;
  for (const auto& a : args) {
    bool plain = !a.empty();
    for (char ch : a)
      plain =
          plain && (std::isalnum(static_cast<unsigned char>(ch)) || std::strchr("/._-=+:,", ch));
    out += " ";
    if (plain) {
      out += a;
    } else {
      out += "'";
      for (char ch : a) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
      out += "'";
    }
  }
  return out;
}

Runner::Runner(Limits limits, std::string orbita_exe)
    : limits_(limits), exe_(std::move(orbita_exe)) {}

namespace {

[[noreturn]] void child_main(const Case& c, const fs::path& log, std::uint64_t address_space) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int null = ::open("/dev/null", O_RDONLY);
  if (fd < 0 || null < 0) _exit(99);
  ::dup2(null, 0);
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  ::close(null);
  if (address_space > 0) {
    rlimit r{address_space, address_space};
    ::setrlimit(RLIMIT_AS, &r);
  }
  if (c.dir && ::chdir(c.dir->path().c_str()) != 0) _exit(98);
  std::vector<std::string> storage{"orbita"};
  storage.insert(storage.end(), c.args.begin(), c.args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int code = orbita::app::cli_main(static_cast<int>(storage.size()), argv.data());
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  _exit(code);
}

bool has_line_starting(const fs::path& log, const std::string& prefix) {
  std::ifstream in(log, std::ios::binary);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(prefix, 0) == 0) return true;
  return false;
}

// 0 none, 1 a finding, 2 AddressSanitizer refusing an allocation past max_allocation_size_mb
// (its operator new reports and exits instead of throwing std::bad_alloc): the memory bound.
int sanitizer_report(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  int found = 0;
  for (std::string l; std::getline(in, l);) {
    if (l.find("ERROR: AddressSanitizer: requested allocation size") != std::string::npos ||
        l.find("ERROR: AddressSanitizer: allocation-size-too-big") != std::string::npos ||
        l.find("ERROR: AddressSanitizer: out of memory") != std::string::npos)
      found = std::max(found, 2);
    else if (l.find("ERROR: AddressSanitizer") != std::string::npos ||
             l.find("ERROR: LeakSanitizer") != std::string::npos ||
             l.find(": runtime error: ") != std::string::npos)
      return 1;
  }
  return found;
}

}  // namespace

void Runner::start(Case c) {
  std::string why;
  if (c.dir && !c.dir->ready(&why)) {
    ++notes_["skipped (" + c.kind + "): input not made: " + why.substr(0, 60)];
    return;
  }
  const fs::path log = (c.dir ? c.dir->path() : orbita_test::scratch_root()) /
                       ("case" + std::to_string(serial_++) + ".log");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::perror("fuzz_cli: fork");
    std::exit(3);
  }
  if (pid == 0) child_main(c, log, limits_.address_space);
  running_.push_back({pid, std::move(c), std::chrono::steady_clock::now(), log});
}

void Runner::report_failure(const Running& r, Verdict v, const std::string& detail) const {
  if (r.c.dir) r.c.dir->keep();
  std::ostringstream o;
  o << "FAIL " << r.c.name << " [" << r.c.kind << "]: " << verdict_name(v) << " " << detail
    << "\n    mutation: " << r.c.mutation << "\n    input:    " << r.c.input.string()
    << "\n    rerun:    (cd " << (r.c.dir ? r.c.dir->path().string() : ".") << " && "
    << shell_line(exe_, r.c.args) << ")\n    log:      " << r.log.string() << "\n"
    << tail_of(r.log, 12);
  std::cout << o.str() << std::flush;
}

void Runner::finish(Running& r, int status, bool timed_out) {
  Verdict v;
  std::string detail;
  int code = -1;
  if (timed_out) {
    v = Verdict::hang;
    detail = "(killed after " + std::to_string(static_cast<int>(limits_.seconds)) + " s)";
  } else if (WIFSIGNALED(status)) {
    v = Verdict::signal;
    detail = std::string("(") + strsignal(WTERMSIG(status)) + ", signal " +
             std::to_string(WTERMSIG(status)) + ")";
  } else {
    code = WEXITSTATUS(status);
    const int report = sanitizer_report(r.log);
    if (report == 1) {
      v = Verdict::sanitizer;
    } else if (report == 2) {
      v = Verdict::exit1;
      ++notes_[r.c.kind + ": allocation past the bound refused by AddressSanitizer"];
    } else if (code == 0) {
      v = Verdict::exit0;
    } else if (code != 1 && code != 2) {
      v = Verdict::bad_exit;
      detail = "(exit " + std::to_string(code) + ")";
    } else if (!has_line_starting(r.log, "orbita:")) {
      v = Verdict::no_message;
      detail = "(exit " + std::to_string(code) + " without an 'orbita:' line)";
    } else {
      v = code == 1 ? Verdict::exit1 : Verdict::exit2;
    }
  }
  ++counts_[r.c.kind][v];
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
  seconds_[r.c.kind] += secs;
  slowest_.emplace_back(secs, r.c.name + " [" + r.c.kind + "] " + verdict_name(v));
  std::sort(slowest_.rbegin(), slowest_.rend());
  if (slowest_.size() > 40) slowest_.pop_back();
  last_verdict_ = v;
  last_code_ = code;
  if (is_failure(v)) {
    ++failures_;
    report_failure(r, v, detail);
  } else if (r.c.then) {
    if (auto next = r.c.then(code)) queue_.push_back(std::move(*next));
  }
}

void Runner::run(std::vector<Case> cases) {
  for (auto& c : cases) queue_.push_back(std::move(c));
  cases.clear();
  const auto bound = std::chrono::duration<double>(limits_.seconds);
  while (!queue_.empty() || !running_.empty()) {
    while (!queue_.empty() && static_cast<int>(running_.size()) < limits_.parallel) {
      Case c = std::move(queue_.front());
      queue_.pop_front();
      start(std::move(c));
    }
    bool progressed = false;
    for (std::size_t i = 0; i < running_.size();) {
      int status = 0;
      const pid_t got = ::waitpid(running_[i].pid, &status, WNOHANG);
      bool timed_out = false;
      if (got == 0 && std::chrono::steady_clock::now() - running_[i].start > bound) {
        ::kill(running_[i].pid, SIGKILL);
        ::waitpid(running_[i].pid, &status, 0);
        timed_out = true;
      } else if (got == 0) {
        ++i;
        continue;
      }
      Running r = std::move(running_[i]);
      running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(i));
      finish(r, status, timed_out);
      progressed = true;
    }
    if (!progressed) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

Verdict Runner::run_one(Case c, int* code) {
  auto then = std::move(c.then);
  c.then = nullptr;
  run({std::move(c)});
  if (code) *code = last_code_;
  return *last_verdict_;
}

void Runner::print_summary(const std::string& title) const {
  std::cout << "\n== " << title << " ==\n";
  int total = 0;
  for (const auto& [kind, by] : counts_) {
    std::cout << "  " << kind << ":";
    for (const auto& [v, n] : by) {
      std::cout << "  " << verdict_name(v) << " " << n;
      total += n;
    }
    std::cout << "  (" << seconds_.at(kind) << " s)\n";
  }
  std::cout << "  slowest cases:\n";
  for (const auto& [secs, name] : slowest_) std::cout << "    " << secs << " s  " << name << "\n";
  for (const auto& [note, n] : notes_) std::cout << "  note: " << note << ": " << n << "\n";
  std::cout << "  " << total << " cases, " << failures_ << " failures\n" << std::flush;
}

}  // namespace orbita_fuzz
