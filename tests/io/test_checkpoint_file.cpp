// Checkpoints carry a checksum of their datasets: a checkpoint reads back verified, and one whose
// values changed, that lacks its group, or whose file is cut short is refused with its reason.
// Checkpoint files are named by step and listed in step order.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "h5/h5.hpp"
#include "h5/seal.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/checkpoint.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/test_support/scratch.hpp"

namespace fs = std::filesystem;
using namespace orbita;

namespace {

fs::path temp_dir(const std::string& name) {
  return orbita_test::scratch_dir("ckpt_" + name);
}

io::CheckpointState sample_state() {
  io::CheckpointState s;
  s["x"] = std::vector<double>(10000);  // large enough to be stored compressed
  for (std::size_t i = 0; i < s["x"].size(); ++i) s["x"][i] = 0.25 * static_cast<double>(i);
  s["clock"] = {1.5, 0.01};
  s["orbita_step"] = {42};
  return s;
}

std::string refusal(const fs::path& p) {
  try {
    io::read_checkpoint(p);
  } catch (const FileError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(CheckpointFile, ChecksumCoversNamesLengthsAndValues) {
  const io::CheckpointState a = sample_state();
  io::CheckpointState b = a;
  EXPECT_EQ(io::checkpoint_checksum(a), io::checkpoint_checksum(b));
  EXPECT_EQ(io::checkpoint_checksum(a).rfind("fnv1a64:", 0), 0u);
  b["x"][1234] = std::nextafter(b["x"][1234], 1e9);
  EXPECT_NE(io::checkpoint_checksum(a), io::checkpoint_checksum(b));
  io::CheckpointState c = a, d = a;
  c["clock"].push_back(0.0);
  d["clocK"] = d["clock"];
  d.erase("clock");
  EXPECT_NE(io::checkpoint_checksum(a), io::checkpoint_checksum(c));
  EXPECT_NE(io::checkpoint_checksum(a), io::checkpoint_checksum(d));
}

TEST(CheckpointFile, RoundTripIsVerified) {
  const fs::path dir = temp_dir("roundtrip");
  const auto path = io::checkpoint_file_path(dir, 42);
  EXPECT_EQ(path.filename(), "checkpoint_00000042.h5");
  io::write_checkpoint_file(path, 1.5, 42, sample_state());
  const io::Checkpoint c = io::read_checkpoint(path);
  EXPECT_TRUE(c.verified);
  EXPECT_EQ(c.time, 1.5);
  EXPECT_EQ(c.step, 42u);
  EXPECT_EQ(c.state, sample_state());
  EXPECT_EQ(io::read_step(path), 42u);
  fs::remove_all(dir);
}

TEST(CheckpointFile, SnapshotCheckpointIsVerified) {
  const fs::path dir = temp_dir("snapshot");
  io::SnapshotContent s;
  s.time = 2.0;
  s.step = 42;
  const io::CheckpointState state = sample_state();
  s.checkpoint = io::view_of(state);
  const auto path = io::snapshot_path(dir, 3);
  io::write_snapshot(path, s);
  const io::Checkpoint c = io::read_checkpoint(path);
  EXPECT_TRUE(c.verified);
  EXPECT_EQ(c.state, sample_state());
  // The checkpoint-less snapshot: refused with the reason.
  s.checkpoint.clear();
  io::write_snapshot(io::snapshot_path(dir, 4), s);
  EXPECT_NE(refusal(io::snapshot_path(dir, 4)).find("no /Checkpoint group"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CheckpointFile, ChangedValuesAreAChecksumMismatch) {
  const fs::path dir = temp_dir("mismatch");
  const auto path = io::checkpoint_file_path(dir, 42);
  io::write_checkpoint_file(path, 1.5, 42, sample_state());
  {
    io::h5::File f = io::h5::File::open_write(path);
    io::h5::Group ck = io::h5::Group(f).open_group("Checkpoint");
    const std::vector<double> clock{1.5, 0.02};
    ck.write("clock", {2}, clock.data());  // replaces the dataset, leaves the checksum
  }
  io::h5::seal(path);  // a whole-file seal over the change: the group's own checksum still tells
  const std::string why = refusal(path);
  EXPECT_NE(why.find("checksum mismatch"), std::string::npos) << why;
  EXPECT_NE(why.find(path.string()), std::string::npos) << why;
  fs::remove_all(dir);
}

TEST(CheckpointFile, TruncatedFileIsRefused) {
  const fs::path dir = temp_dir("truncated");
  const auto path = io::checkpoint_file_path(dir, 7);
  io::write_checkpoint_file(path, 1.5, 7, sample_state());
  fs::resize_file(path, fs::file_size(path) / 2);
  EXPECT_NE(refusal(path), "(accepted)");
  EXPECT_THROW(io::read_step(dir / "absent.h5"), FileError);
  fs::remove_all(dir);
}

TEST(CheckpointFile, ListedInStepOrder) {
  const fs::path dir = temp_dir("list");
  for (std::uint64_t step : {900u, 12u, 123456789u})
    io::write_checkpoint_file(io::checkpoint_file_path(dir, step), 0.0, step, sample_state());
  std::ofstream(dir / "checkpoint_x.h5") << "not one of ours";
  const auto files = io::list_checkpoint_files(dir);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "checkpoint_00000012.h5");
  EXPECT_EQ(files[1].filename(), "checkpoint_00000900.h5");
  EXPECT_EQ(files[2].filename(), "checkpoint_123456789.h5");
  fs::remove_all(dir);
}
