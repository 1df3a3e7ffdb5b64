// Outputs of several part files (orbita/io/parts.hpp), written here as two ranks would: the
// joined snapshot reads back as the concatenation of the parts in file order (particles, the
// per-particle checkpoint entries; the shared ones from the joined file), its datasets are
// virtual, and a joined file whose part is missing or damaged is refused naming the part.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/io/parts.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/test_support/scratch.hpp"

namespace fs = std::filesystem;
using namespace orbita;

namespace {

fs::path temp_dir(const std::string& name) {
  return orbita_test::scratch_dir("parts_" + name);
}

// Rank k's gas: n particles with ids 100 k + i and x = ids (a lattice of 5000+ rows is chunked).
GasParticles rank_gas(int k, std::size_t n) {
  GasParticles g;
  g.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.id[i] = 100000 * static_cast<std::uint64_t>(k) + i;
    g.x[i] = static_cast<double>(g.id[i]);
    g.m[i] = 1.0 + k;
  }
  return g;
}

struct TwoRanks {
  GasParticles gas[2] = {rank_gas(0, 5000), rank_gas(1, 3)};
  io::CheckpointState per_particle[2], shared;
  io::CheckpointView views[2];
  std::vector<io::OutputPart> parts;

  TwoRanks() {
    shared["clock"] = {0.5, 7, 0};
    shared["mpi_counts"] = {5000, 3};
    for (int k = 0; k < 2; ++k) {
      per_particle[k]["sph_x"] = gas[k].x;
      views[k] = io::view_of(per_particle[k]);
      io::OutputPart p;
      p.gas = gas[k].size();
      p.lengths["sph_x"] = gas[k].size();
      parts.push_back(p);
    }
  }

  io::SnapshotContent content(int k) const {
    io::SnapshotContent c;
    c.time = 0.5;
    c.step = 7;
    c.index = 3;
    c.gas = gas[k].view();
    return c;
  }

  fs::path write(const fs::path& dir) const {
    for (int k = 0; k < 2; ++k) {
      io::SnapshotContent c = content(k);
      c.checkpoint = views[k];
      io::write_snapshot_part(io::snapshot_part_path(dir, 3, k), c, 5003, 2);
    }
    io::SnapshotContent joined = content(0);
    const io::CheckpointView shared_view = io::view_of(shared);
    joined.checkpoint = shared_view;
    const fs::path path = io::snapshot_path(dir, 3);
    io::write_snapshot_of_parts(path, joined, parts);
    return path;
  }
};

}  // namespace

TEST(OutputParts, JoinedSnapshotReadsAsTheConcatenationOfItsParts) {
  const fs::path dir = temp_dir("joined");
  const TwoRanks r;
  const fs::path path = r.write(dir);
  EXPECT_TRUE(fs::exists(dir / "snapdir_0003" / "snapshot_0003.1.h5"));
  EXPECT_EQ(io::parts_dir_of(path), dir / "snapdir_0003");
  const io::Snapshot s = io::read_snapshot(path);
  ASSERT_EQ(s.gas.count, 5003u);
  EXPECT_EQ(s.gas.ids[4999], 4999u);
  EXPECT_EQ(s.gas.ids[5000], 100000u);
  const io::Dataset* x = s.gas.find("Coordinates");
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->values[3 * 5002], 100002.0);
  EXPECT_EQ(s.checkpoint.at("sph_x").size(), 5003u);
  EXPECT_EQ(s.checkpoint.at("sph_x")[5001], 100001.0);

  const io::Checkpoint c = io::read_checkpoint(path);  // parts' checksums and the joined one's
  EXPECT_TRUE(c.verified);
  EXPECT_EQ(c.state.at("clock"), r.shared.at("clock"));
  EXPECT_EQ(c.state.at("sph_x")[4999], 4999.0);

  // A part is itself a snapshot of its own particles, counting the whole.
  const io::Snapshot p1 = io::read_snapshot(io::snapshot_part_path(dir, 3, 1));
  EXPECT_EQ(p1.gas.count, 3u);
  fs::remove_all(dir);
}

TEST(OutputParts, MissingOrDamagedPartIsRefusedByName) {
  const fs::path dir = temp_dir("missing");
  const fs::path path = TwoRanks().write(dir);
  const fs::path part = io::snapshot_part_path(dir, 3, 0);
  auto refusal = [&] {
    try {
      io::read_snapshot(path);
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  {
    std::fstream f(part, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(-100, std::ios::end);
    f.put('\x5a');
  }
  EXPECT_NE(refusal().find("snapshot_0003.0.h5"), std::string::npos) << refusal();
  fs::remove(part);
  EXPECT_NE(refusal().find("snapshot_0003.0.h5 is missing"), std::string::npos) << refusal();
  EXPECT_THROW(io::read_checkpoint(path), FileError);
  fs::remove_all(dir);
}

TEST(OutputParts, CheckpointFileOfPartsRestoresTheWholeState) {
  const fs::path dir = temp_dir("ckpt");
  const TwoRanks r;
  for (int k = 0; k < 2; ++k) {
    const fs::path part = io::checkpoint_part_path(dir, 7, k);
    fs::create_directories(part.parent_path());
    io::write_checkpoint_file(part, 0.5, 7, r.views[k]);
  }
  const fs::path path = io::checkpoint_file_path(dir, 7);
  io::write_checkpoint_file_of_parts(path, 0.5, 7, io::view_of(r.shared), r.parts);
  EXPECT_EQ(io::parts_dir_of(path), dir / "ckptdir_00000007");
  const io::Checkpoint c = io::read_checkpoint(path);
  EXPECT_TRUE(c.verified);
  EXPECT_EQ(c.step, 7u);
  ASSERT_EQ(c.state.at("sph_x").size(), 5003u);
  EXPECT_EQ(c.state.at("sph_x")[5002], 100002.0);
  EXPECT_EQ(io::list_checkpoint_files(dir), std::vector<fs::path>{path});
  fs::remove_all(dir);
}
