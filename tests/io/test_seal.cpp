// Whole-file seals: a snapshot whose bytes changed or that was cut short after writing is refused
// with a FileError before libhdf5 parses it; unsealed HDF5 files open as before.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "h5/h5.hpp"
#include "h5/seal.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/seal.hpp"
#include "orbita/test_support/scratch.hpp"

namespace fs = std::filesystem;
using namespace orbita::io;

namespace {

fs::path scratch_file(const std::string& name) {
  const fs::path d = orbita_test::scratch_root() / "seal";
  fs::create_directories(d);
  return d / name;
}

// A small HDF5 file with one dataset, sealed or not.
fs::path make_file(const std::string& name, bool sealed) {
  const fs::path p = scratch_file(name);
  {
    h5::File f = h5::File::create(p, sealed);
    h5::Group root(f);
    std::vector<double> v(1000);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.5 * static_cast<double>(i);
    root.write("values", {hsize_t(v.size())}, v.data());
  }
  if (sealed) h5::seal(p);
  return p;
}

std::string refusal(const fs::path& p) {
  try {
    h5::File::open_read(p);
  } catch (const orbita::FileError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(Seal, SealedFileOpensAndCarriesItsChecksum) {
  const fs::path p = make_file("good.h5", true);
  EXPECT_NO_THROW(h5::verify_seal(p));
  EXPECT_NO_THROW(h5::File::open_read(p));
  std::ifstream in(p, std::ios::binary);
  std::string head(14, '\0');
  in.read(head.data(), 14);
  EXPECT_EQ(head, "ORBITA-SEAL-1\n");
}

TEST(Seal, FlippedByteAnywhereAfterTheUserBlockIsRefused) {
  const fs::path good = make_file("flip_src.h5", true);
  const auto size = fs::file_size(good);
  for (std::uintmax_t off : {std::uintmax_t{512}, std::uintmax_t{600}, size / 2, size - 1}) {
    const fs::path p = scratch_file("flip.h5");
    fs::copy_file(good, p, fs::copy_options::overwrite_existing);
    std::fstream f(p, std::ios::binary | std::ios::in | std::ios::out);
    f.seekg(static_cast<std::streamoff>(off));
    char c = 0;
    f.read(&c, 1);
    f.seekp(static_cast<std::streamoff>(off));
    c = static_cast<char>(c ^ 0x01);
    f.write(&c, 1);
    f.close();
    const std::string msg = refusal(p);
    EXPECT_NE(msg.find("damaged: contents changed after writing"), std::string::npos)
        << "offset " << off << ": " << msg;
  }
}

TEST(Seal, TruncatedFileIsRefusedWithItsSizes) {
  const fs::path p = scratch_file("cut.h5");
  fs::copy_file(make_file("cut_src.h5", true), p, fs::copy_options::overwrite_existing);
  const auto size = fs::file_size(p);
  fs::resize_file(p, size / 3);
  const std::string msg = refusal(p);
  EXPECT_NE(msg.find("(cut short)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("written as " + std::to_string(size)), std::string::npos) << msg;
}

TEST(Seal, DamagedSealIsRefusedAndResealingAcceptsAnEdit) {
  const fs::path p = scratch_file("magic.h5");
  fs::copy_file(make_file("magic_src.h5", true), p, fs::copy_options::overwrite_existing);
  {
    std::fstream f(p, std::ios::binary | std::ios::in | std::ios::out);
    f.write("XXXXXXXX", 8);  // the seal's first bytes; the HDF5 data at 512 is intact
  }
  EXPECT_NE(refusal(p).find("damaged: its seal (first 512 bytes) was changed"), std::string::npos);
  EXPECT_THROW(orbita::io::reseal(p), orbita::FileError);  // no longer an Orbita seal
  const fs::path q = make_file("edited.h5", true);
  {
    std::fstream f(q, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(-1, std::ios::end);
    f.put('\x5a');  // an edit after writing
  }
  EXPECT_NE(refusal(q).find("orbita seal " + q.string()), std::string::npos) << refusal(q);
  orbita::io::reseal(q);
  EXPECT_NO_THROW(h5::verify_seal(q));
}

TEST(Seal, UnsealedFilesOpenUnchecked) {
  const fs::path p = make_file("plain.h5", false);
  EXPECT_NO_THROW(h5::verify_seal(p));
  EXPECT_NO_THROW(h5::File::open_read(p));
}

TEST(Seal, ChecksumCoversEveryByteAndTheTail) {
  std::vector<unsigned char> a(21, 7);
  const auto h0 = h5::seal_checksum(a.data(), a.size(), 1);
  a[20] = 8;  // a tail byte
  EXPECT_NE(h5::seal_checksum(a.data(), a.size(), 1), h0);
  a[20] = 7;
  a[3] = 9;  // inside a word
  EXPECT_NE(h5::seal_checksum(a.data(), a.size(), 1), h0);
}
