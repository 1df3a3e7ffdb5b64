#pragma once
// Runs fuzz cases: each one in a forked child that calls orbita::app::cli_main, with its output in
// a log file, a wall-clock bound and (without AddressSanitizer) an address-space bound.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orbita_fuzz {

// A case's working directory: removed when the last case using it is done, unless one failed.
class CaseDir {
 public:
  // `prepare` fills the directory just before its first case starts (so that the corpus is never
  // all on disk at once); if it throws, the cases of this directory are skipped.
  explicit CaseDir(std::filesystem::path p, std::function<void()> prepare = nullptr);
  ~CaseDir();
  CaseDir(const CaseDir&) = delete;
  CaseDir& operator=(const CaseDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void keep() { keep_ = true; }
  // Runs `prepare` once; false if it failed (the reason in `why`).
  bool ready(std::string* why);

 private:
  std::filesystem::path path_;
  bool keep_ = false;
  std::function<void()> prepare_;
  int state_ = 0;  // 0 not prepared, 1 ready, 2 failed
  std::string why_;
};

struct Case {
  std::string name;      // e.g. "scene/sod/017"
  std::string kind;      // category of the summary: "check", "run", "info", "render", "resume"
  std::string mutation;  // what made the input, for the report
  std::filesystem::path input;  // the damaged file, kept on failure for a rerun by hand
  std::shared_ptr<CaseDir> dir;
  std::vector<std::string> args;  // argv without the program name
  // Called with the exit code when the case passed; may return a follow-up case (check -> run).
  std::function<std::optional<Case>(int)> then;
};

enum class Verdict { exit0, exit1, exit2, signal, hang, bad_exit, no_message, sanitizer };
const char* verdict_name(Verdict v);
bool is_failure(Verdict v);

struct Limits {
  double seconds = 20;                       // wall clock per case
  std::uint64_t address_space = 4ull << 30;  // RLIMIT_AS in bytes, 0 = none
  int parallel = 2;
};

class Runner {
 public:
  Runner(Limits limits, std::string orbita_exe);
  // Runs every case (and their follow-ups) to the end; failures are reported as they come.
  void run(std::vector<Case> cases);
  // Runs one case and returns its verdict and exit code (for building the corpus inputs).
  Verdict run_one(Case c, int* code = nullptr);
  int failures() const { return failures_; }
  void print_summary(const std::string& title) const;
  // Extra counters of the summary (e.g. "resume/exit2: no snapshot with a checkpoint").
  std::map<std::string, int>& notes() { return notes_; }

 private:
  struct Running {
    pid_t pid;
    Case c;
    std::chrono::steady_clock::time_point start;
    std::filesystem::path log;
  };
  void start(Case c);
  void finish(Running& r, int status, bool timed_out);
  void report_failure(const Running& r, Verdict v, const std::string& detail) const;

  Limits limits_;
  std::string exe_;
  std::deque<Case> queue_;
  std::vector<Running> running_;
  std::map<std::string, std::map<Verdict, int>> counts_;  // kind -> verdict -> cases
  std::map<std::string, int> notes_;
  std::map<std::string, double> seconds_;                // kind -> wall seconds of its cases
  std::vector<std::pair<double, std::string>> slowest_;  // seconds, case
  int failures_ = 0;
  int serial_ = 0;
  std::optional<Verdict> last_verdict_;
  int last_code_ = -1;
};

// The log's last lines, for reports.
std::string tail_of(const std::filesystem::path& log, std::size_t lines);
// A shell-quoted command line to rerun a case by hand.
std::string shell_line(const std::string& exe, const std::vector<std::string>& args);

}  // namespace orbita_fuzz
