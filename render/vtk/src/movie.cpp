#include "movie.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "orbita/io/atomic_file.hpp"

extern char** environ;

namespace orbita::render::detail {
namespace fs = std::filesystem;

namespace {

// A directory of links frame_000000.png, ... to `frames`, removed with this object: ffmpeg's
// numbered-image input then takes exactly these frames, whatever else the directory holds.
class FrameLinks {
 public:
  FrameLinks(const std::vector<fs::path>& frames, const fs::path& beside)
      : dir_(beside.parent_path() / (".movie_frames." + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06zu.png", k);
      fs::create_symlink(fs::absolute(frames[k]), dir_ / name);
    }
  }
  ~FrameLinks() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  FrameLinks(const FrameLinks&) = delete;
  FrameLinks& operator=(const FrameLinks&) = delete;
  fs::path pattern() const { return dir_ / "frame_%06d.png"; }

 private:
  fs::path dir_;
};

}  // namespace

std::optional<fs::path> find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / program;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return std::nullopt;
}

std::optional<std::string> encode_movie(const std::vector<fs::path>& frames, const fs::path& out,
                                        int fps) {
  const auto ffmpeg = find_program("ffmpeg");
  if (!ffmpeg) return "ffmpeg not found on PATH: frames written, no movie";
  if (frames.empty()) return "no frames were rendered: no movie";
  std::optional<FrameLinks> links;
  try {
    links.emplace(frames, out);
  } catch (const fs::filesystem_error& e) {
    return std::string("cannot link the frames for ffmpeg: ") + e.what();
  }
  io::AtomicFile file(out);
  // Even frame sizes for yuv420p; the format is named because the temporary name has no .mp4.
  std::vector<std::string> args{ffmpeg->string(),
                                "-y",
                                "-loglevel",
                                "error",
                                "-framerate",
                                std::to_string(fps),
                                "-i",
                                links->pattern().string(),
                                "-vf",
                                "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                "-c:v",
                                "libx264",
                                "-pix_fmt",
                                "yuv420p",
                                "-f",
                                "mp4",
                                file.temp_path().string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    return "could not start " + ffmpeg->string();
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ") on " +
           std::to_string(frames.size()) + " frames";
  file.commit();
  return std::nullopt;
}

}  // namespace orbita::render::detail
