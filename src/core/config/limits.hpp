#pragma once
// Bounds a scene's text must keep before the TOML parser sees it (not a public header). toml11
// parses nested arrays and tables recursively and re-scans a line for every error it formats, so
// a hostile file (10,000 nested arrays, a 1 MB dotted key) could overflow the stack or take
// minutes; no scene needs more than a few levels or lines longer than a few hundred characters.
#include <cstddef>
#include <string>

namespace orbita::detail {

inline constexpr std::size_t kMaxSceneBytes = 8u << 20;  // 8 MiB
inline constexpr std::size_t kMaxLineBytes = 64u << 10;  // 64 KiB
inline constexpr int kMaxNesting = 32;                   // arrays and inline tables

// Throws FileError naming `name` and the line when the text passes one of the bounds.
void check_scene_limits(const std::string& text, const std::string& name);

}  // namespace orbita::detail
