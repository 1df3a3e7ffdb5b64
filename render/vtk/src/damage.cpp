// Messages about damaged input files (damage.hpp, render_run.hpp).
#include "damage.hpp"

#include <fmt/format.h>

#include "orbita/render/render_run.hpp"

namespace orbita::render {

namespace detail {

std::string without_path(const std::string& why, const std::filesystem::path& path) {
  std::string r = why;
  const std::string p = path.string(), head = p + ": ";
  if (r.rfind(head, 0) == 0) r = r.substr(head.size());
  if (r.size() > p.size() && r.compare(r.size() - p.size(), p.size(), p) == 0) {
    r.resize(r.size() - p.size());
    while (!r.empty() && (r.back() == ' ' || r.back() == ':')) r.pop_back();
  }
  return r.empty() ? why : r;
}

}  // namespace detail

std::string damage_summary(const RenderSummary& s) {
  std::string msg;
  if (!s.damaged.empty()) {
    std::string names;
    for (const auto& d : s.damaged)
      names += (names.empty() ? "" : ", ") + d.path.filename().string();
    msg = fmt::format("{} of {} snapshots could not be read: {}", s.damaged.size(), s.snapshots,
                      names);
  }
  if (s.damaged_timeseries)
    msg += (msg.empty() ? "" : "; ") + s.damaged_timeseries->path.string() +
           " could not be read: " + s.damaged_timeseries->reason;
  return msg;
}

}  // namespace orbita::render
