#pragma once
// Movies through the ffmpeg command-line tool (not linked: run as a child process).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace orbita::render::detail {

// Absolute path of `program` on PATH, if any.
std::optional<std::filesystem::path> find_program(const std::string& program);

// Encodes the PNG `frames` (in that order) to `out` (H.264, yuv420p, `fps` frames per second),
// written under a temporary name and renamed. Returns an explanation when it could not (no frames,
// ffmpeg missing or failing); nullopt on success.
std::optional<std::string> encode_movie(const std::vector<std::filesystem::path>& frames,
                                        const std::filesystem::path& out, int fps);

}  // namespace orbita::render::detail
