#include "movie.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <vector>

extern char** environ;

namespace orbita::render::detail {

std::optional<std::filesystem::path> find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path p = std::filesystem::path(dir) / program;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return std::nullopt;
}

std::optional<std::string> encode_movie(const std::filesystem::path& dir, const std::string& prefix,
                                        const std::filesystem::path& out, int fps) {
  const auto ffmpeg = find_program("ffmpeg");
  if (!ffmpeg) return "ffmpeg not found on PATH: frames written, no movie";
  const std::string pattern = (dir / (prefix + "*.png")).string();
  // Even frame sizes for yuv420p; glob input keeps index order of the zero-padded names.
  std::vector<std::string> args{ffmpeg->string(), "-y",         "-loglevel",
                                "error",          "-framerate", std::to_string(fps),
                                "-pattern_type",  "glob",       "-i",
                                pattern,          "-vf",        "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                "-c:v",           "libx264",    "-pix_fmt",
                                "yuv420p",        out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    return "could not start " + ffmpeg->string();
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ") on " + pattern;
  return std::nullopt;
}

}  // namespace orbita::render::detail
