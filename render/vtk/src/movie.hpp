#pragma once
// Movies through the ffmpeg command-line tool (not linked: run as a child process).
#include <filesystem>
#include <optional>
#include <string>

namespace orbita::render::detail {

// Absolute path of `program` on PATH, if any.
std::optional<std::filesystem::path> find_program(const std::string& program);

// Encodes dir/prefix*.png (in name order) to `out` (H.264, yuv420p, `fps` frames per second).
// Returns an explanation when it could not (ffmpeg missing or failing); nullopt on success.
std::optional<std::string> encode_movie(const std::filesystem::path& dir, const std::string& prefix,
                                        const std::filesystem::path& out, int fps);

}  // namespace orbita::render::detail
