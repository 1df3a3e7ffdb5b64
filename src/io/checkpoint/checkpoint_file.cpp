// Checkpoint groups with their checksum, checkpoint files, and reading a checkpoint back.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <regex>
#include <set>

#include "checkpoint/checkpoint_group.hpp"
#include "h5/seal.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/atomic_file.hpp"
#include "snapshot/parts_internal.hpp"

namespace orbita::io {

namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
// Values made at a time for the checksum of a made (not stored) checkpoint array.
constexpr std::size_t kMadeBlock = 65536;

void fnv1a(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= kFnvPrime;
  }
}

const std::regex& checkpoint_pattern() {
  static const std::regex pattern(R"(checkpoint_(\d{8,})\.h5)");
  return pattern;
}

}  // namespace

CheckpointView view_of(const CheckpointState& state) {
  CheckpointView v;
  for (const auto& [name, values] : state) v.emplace(name, std::span<const double>(values));
  return v;
}

std::string checkpoint_checksum(const CheckpointState& state) {
  return checkpoint_checksum(view_of(state));
}

std::string checkpoint_checksum(const CheckpointView& state) {
  std::uint64_t h = kFnvOffset;
  std::vector<double> scratch;
  for (const auto& [name, values] : state) {
    fnv1a(h, name.data(), name.size() + 1);  // with the terminating zero: names stay apart
    const std::uint64_t n = values.size();
    fnv1a(h, &n, sizeof n);
    values.for_each_block(kMadeBlock, scratch, [&h](std::size_t, std::span<const double> v) {
      fnv1a(h, v.data(), v.size() * sizeof(double));
    });
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

void write_checkpoint_group(const h5::Group& root, const CheckpointView& state,
                            const PartEntries& parts) {
  h5::Group ck = root.create_group("Checkpoint");
  ck.attr("description",
          std::string("Integrator state for bit-identical restart (orbita run --resume)"));
  ck.attr("checksum", checkpoint_checksum(state));
  if (!parts.empty())
    ck.attr("checksum_covers",
            std::string("the entries stored here; each part file's /Checkpoint has its own"));
  for (const auto& [k, sources] : parts) ck.write_virtual(k, {}, false, sources);
  for (const auto& [k, v] : state) {
    if (v.data() || v.size() == 0) {
      ck.write(k, {v.size()}, v.data());
    } else {
      const CheckpointArray& a = v;
      ck.write_rows(k, {v.size()},
                    h5::Group::DoubleRows([&a](hsize_t first, hsize_t count, double* out) {
                      a.copy(first, std::span<double>(out, count));
                    }));
    }
  }
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  h5::File f = h5::File::open_read(path);
  h5::Group root(f);
  Checkpoint c;
  h5::Group header = root.open_group("Header");
  c.time = header.attr_double("Time");
  c.step = static_cast<std::uint64_t>(header.attr_int("Step"));
  if (!root.has("Checkpoint")) throw FileError(path.string() + ": no /Checkpoint group");
  // Written by several ranks: each part's entries are checked against the part's own checksum
  // and this file's checksum covers the rest.
  std::set<std::string> in_parts;
  for (const auto& part : checked_part_files(header, path))
    for (const auto& [name, values] : read_checkpoint(part).state) in_parts.insert(name);
  h5::Group ck = root.open_group("Checkpoint");
  for (const auto& name : ck.children()) c.state[name] = ck.read_doubles(name);
  if (ck.has_attr("checksum")) {
    const std::string stored = ck.attr_string("checksum");
    CheckpointView own = view_of(c.state);
    for (const auto& name : in_parts) own.erase(name);
    const std::string computed = checkpoint_checksum(own);
    if (stored != computed)
      throw FileError(fmt::format("{}: /Checkpoint checksum mismatch (stored {}, computed {})",
                                  path.string(), stored, computed));
    c.verified = true;
  }
  return c;
}

std::uint64_t read_step(const std::filesystem::path& path) {
  h5::File f = h5::File::open_read(path);
  h5::Group root(f);
  return static_cast<std::uint64_t>(root.open_group("Header").attr_int("Step"));
}

void write_checkpoint_file(const std::filesystem::path& path, double time, std::uint64_t step,
                           const CheckpointState& state) {
  write_checkpoint_file(path, time, step, view_of(state));
}

void write_checkpoint_file(const std::filesystem::path& path, double time, std::uint64_t step,
                           const CheckpointView& state) {
  write_checkpoint_file_with(path, time, step, state, nullptr);
}

void write_checkpoint_file_with(const std::filesystem::path& path, double time, std::uint64_t step,
                                const CheckpointView& state, const JoinedParts* joined) {
  AtomicFile out(path);
  {
    h5::File f = h5::File::create(out.temp_path(), /*sealed=*/true);
    h5::Group root(f);
    h5::Group header = root.create_group("Header");
    header.attr("Time", time);
    header.attr("Step", static_cast<std::int64_t>(step));
    header.attr("Code", std::string("Orbita"));
    if (joined) {
      header.attr("PartFiles", part_list(*joined));
      write_checkpoint_group(root, state, checkpoint_sources(*joined));
    } else {
      write_checkpoint_group(root, state);
    }
    f.flush();
  }
  h5::seal(out.temp_path());  // the file is closed: checksum it before it is renamed in place
  out.commit();
}

std::filesystem::path checkpoint_file_path(const std::filesystem::path& dir, std::uint64_t step) {
  return dir / fmt::format("checkpoint_{:08d}.h5", step);
}

std::vector<std::filesystem::path> list_checkpoint_files(const std::filesystem::path& dir) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, m, checkpoint_pattern()))
      found.emplace_back(std::stoull(m[1].str()), e.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> out;
  for (auto& [step, p] : found) out.push_back(std::move(p));
  return out;
}

}  // namespace orbita::io
