// GADGET and SWIFT initial conditions read back exactly as an independent writer (h5py) wrote
// them, in the file's own units; multi-file snapshots; bad files named with their dataset.
#include <gtest/gtest.h>

#include <filesystem>

#include "h5/h5.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/gadget_ics.hpp"
#include "orbita/test_support/gadget_files.hpp"
#include "orbita/test_support/scratch.hpp"

namespace fs = std::filesystem;
using namespace orbita;

namespace {

const fs::path& files() {
  static const fs::path dir = [] {
    fs::path d = orbita_test::scratch_dir("gadget");
    if (test::have_h5py()) test::write_gadget_ics("gadget,swift,multi,bad", d);
    return d;
  }();
  return dir;
}

#define NEED_WRITER() \
  if (!test::have_h5py()) GTEST_SKIP() << "/usr/bin/python3 has no h5py"

// Every dataset the writer listed equals what the reader returned (exactly: float32 and float64
// values are exact in double, ids are integers).
void expect_as_written(const io::GadgetFile& f, const fs::path& values, double type1_mass) {
  const auto want = test::read_written_values(values);
  ASSERT_FALSE(want.empty());
  for (int t = 0; t < 6; ++t) {
    const io::GadgetParticles& p = f.types[t];
    const std::string g = "PartType" + std::to_string(t) + "/";
    if (!want.count(g + "ParticleIDs")) {
      EXPECT_EQ(p.count, 0u) << g;
      continue;
    }
    const auto& ids = want.at(g + "ParticleIDs");
    ASSERT_EQ(p.count, ids.size()) << g;
    for (std::size_t i = 0; i < p.count; ++i) EXPECT_EQ(static_cast<double>(p.ids[i]), ids[i]);
    auto same = [&](const char* name, const std::vector<double>& got) {
      SCOPED_TRACE(g + name);
      const auto& w = want.at(g + name);
      ASSERT_EQ(got.size(), w.size());
      for (std::size_t i = 0; i < w.size(); ++i) ASSERT_EQ(got[i], w[i]) << i;
    };
    same("Coordinates", p.pos);
    same("Velocities", p.vel);
    if (want.count(g + "Masses"))
      same("Masses", p.mass);
    else
      EXPECT_EQ(p.mass, std::vector<double>(p.count, type1_mass));  // MassTable
    for (const char* n : {"InternalEnergy", "InternalEnergies"})
      if (want.count(g + n)) same(n, p.u);
    for (const char* n : {"SmoothingLength", "SmoothingLengths"})
      if (want.count(g + n)) same(n, p.h);
    if (want.count(g + "Densities")) same("Densities", p.rho);
    if (want.count(g + "Softenings")) same("Softenings", p.softening);
  }
}

}  // namespace

TEST(GadgetIcs, ReadsEveryTypeAsWritten) {
  NEED_WRITER();
  const io::GadgetFile f = io::read_gadget_ics(files() / "ics_gadget.hdf5", {});
  EXPECT_EQ(f.format, io::IcFormat::gadget);
  expect_as_written(f, files() / "ics_gadget.values", 0.0025);
  EXPECT_EQ(f.types[0].h_dataset, "SmoothingLength");
  EXPECT_EQ(f.units.source, "/Header");
  EXPECT_EQ(f.units.length_cgs, 3.085678e21);
  EXPECT_EQ(f.units.mass_cgs, 1.989e43);
  EXPECT_EQ(f.units.velocity_cgs, 1e5);
  EXPECT_TRUE(f.messages.empty());
}

TEST(GadgetIcs, SceneUnitsReplaceTheFiles) {
  NEED_WRITER();
  io::GadgetUnitsOverride o;
  o.velocity_cgs = 2e5;
  const io::GadgetFile f = io::read_gadget_ics(files() / "ics_gadget.hdf5", o);
  EXPECT_EQ(f.units.velocity_cgs, 2e5);
  EXPECT_EQ(f.units.length_cgs, 3.085678e21);
  EXPECT_EQ(f.units.source, "/Header and the scene");
}

TEST(GadgetIcs, ReadsSwiftLayout) {
  NEED_WRITER();
  const io::GadgetFile f = io::read_gadget_ics(files() / "ics_swift.hdf5", {});
  EXPECT_EQ(f.format, io::IcFormat::swift);
  expect_as_written(f, files() / "ics_swift.values", 0.0);
  EXPECT_EQ(f.types[0].h_dataset, "SmoothingLengths");
  EXPECT_EQ(f.units.source, "/Units (SWIFT)");
  EXPECT_EQ(f.units.length_cgs, 3.08567758149e24);
  EXPECT_EQ(f.units.velocity_cgs, 3.08567758149e24 / 3.08567758149e19);
  EXPECT_EQ(f.time, 0.5);
  EXPECT_EQ(f.box_size, 3.0);
}

TEST(GadgetIcs, ReadsEveryPartOfAMultiFileSnapshot) {
  NEED_WRITER();
  for (const char* part : {"ics_multi.0.hdf5", "ics_multi.1.hdf5"}) {
    const io::GadgetFile f = io::read_gadget_ics(files() / part, {});
    ASSERT_EQ(f.parts.size(), 2u);
    expect_as_written(f, files() / "ics_multi.values", 0.0025);
  }
}

namespace {

// The message of the FileError reading `name` throws.
std::string failure(const std::string& name) {
  try {
    io::read_gadget_ics(files() / name, {});
  } catch (const FileError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(GadgetIcs, BadFilesAreNamedWithTheirDataset) {
  NEED_WRITER();
  const std::string missing = failure("bad_missing.hdf5");
  EXPECT_NE(missing.find("bad_missing.hdf5"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing dataset Velocities"), std::string::npos) << missing;
  EXPECT_NE(missing.find("/PartType1"), std::string::npos) << missing;
  const std::string rows = failure("bad_rows.hdf5");
  EXPECT_NE(rows.find("dataset Masses has 39 rows, NumPart_ThisFile says 40"), std::string::npos)
      << rows;
  EXPECT_NE(rows.find("/PartType0"), std::string::npos) << rows;
  const std::string cosmo = failure("bad_cosmo.hdf5");
  EXPECT_NE(cosmo.find("Omega0 = 0.3, Time = 0.02"), std::string::npos) << cosmo;
  EXPECT_NE(cosmo.find("no comoving integration"), std::string::npos) << cosmo;
  EXPECT_NE(failure("bad_entropy.hdf5").find("Flag_Entropy_ICs"), std::string::npos);
  const std::string absent = failure("no_such.hdf5");
  EXPECT_NE(absent.find("no such file"), std::string::npos) << absent;
  EXPECT_NE(absent.find("no_such.hdf5"), std::string::npos) << absent;
}

TEST(GadgetIcs, MultiFileSnapshotWithAMissingPartIsRefused) {
  NEED_WRITER();
  const fs::path alone = files() / "alone";
  fs::create_directories(alone);
  fs::copy_file(files() / "ics_multi.0.hdf5", alone / "ics_multi.0.hdf5",
                fs::copy_options::overwrite_existing);
  try {
    io::read_gadget_ics(alone / "ics_multi.0.hdf5", {});
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("part 1 of 2 of the snapshot is missing"),
              std::string::npos)
        << e.what();
  }
}

TEST(GadgetIcs, SwiftCosmologicalRunIsRefused) {
  NEED_WRITER();
  const fs::path p = files() / "swift_cosmo.hdf5";
  fs::copy_file(files() / "ics_swift.hdf5", p, fs::copy_options::overwrite_existing);
  {
    const io::h5::File f = io::h5::File::open_write(p);
    io::h5::Group(f).open_group("Cosmology").attr_i32("Cosmological run", 1);
  }
  const std::string m = failure("swift_cosmo.hdf5");
  EXPECT_NE(m.find("swift_cosmo.hdf5: attribute 'Cosmological run' is 1"), std::string::npos) << m;
  EXPECT_NE(m.find("(in /Cosmology)"), std::string::npos) << m;
}
