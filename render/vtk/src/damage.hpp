#pragma once
// Messages about damaged input files (render_run.hpp).
#include <filesystem>
#include <string>

namespace orbita::render::detail {

// `why` without the file name that io's messages begin ("FILE: ...") or end ("... FILE") with,
// so that a message naming the file says it once.
std::string without_path(const std::string& why, const std::filesystem::path& path);

}  // namespace orbita::render::detail
