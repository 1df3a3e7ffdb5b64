#pragma once
// The orbita subcommands. Each returns an exit code; exceptions are turned into messages in main.
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/comm.hpp"

namespace orbita::app {

struct RunArgs {
  std::filesystem::path scene;
  std::filesystem::path out;
  std::vector<std::string> sets;
  int threads = 0;
  bool resume = false;
  const std::atomic<bool>* stop = nullptr;
};
// On several ranks (`comm`: mpirun) rank 0 prints and writes; the others run silently.
int run_command(const RunArgs& a, std::shared_ptr<const par::Comm> comm);

struct CheckArgs {
  std::filesystem::path scene;
  std::vector<std::string> sets;
};
int check_command(const CheckArgs& a);

int info_command(const std::filesystem::path& file);

// `orbita compare SCENE [--vary key=v1,v2]... [--out DIR] [--set k=v]... [--threads N]`.
struct CompareArgs {
  std::filesystem::path scene;
  std::vector<std::string> vary;
  bool zip = false;
  std::filesystem::path out;
  std::vector<std::string> sets;
  int threads = 0;
  double timeout = 600;
  double relative_timeout = 20;
  std::string command;  // the command line as typed, for the report
};
int compare_command(const CompareArgs& a);

// `orbita seal FILE...`: re-seals Orbita files that were edited on purpose (io/seal.hpp).
int seal_command(const std::vector<std::filesystem::path>& files);

}  // namespace orbita::app
