// /Header of a GADGET/SWIFT/Orbita file: particle counts, mass table, time, box, file parts; and
// the refusals of what Orbita cannot start from (comoving ICs, entropy ICs).
#include <fmt/format.h>

#include <regex>

#include "gadget/gadget_internal.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::io::gadget {

namespace {

// A per-type attribute: 6 entries (GADGET), or 7 (SWIFT, type 6: neutrinos, which must be 0).
std::array<double, 6> six(const h5::Group& g, const std::string& name) {
  const std::vector<double> v = g.attr_doubles(name);
  if (v.size() < 6)
    g.fail(fmt::format("attribute {} has {} entries, expected 6 (one per type)", name, v.size()));
  for (std::size_t t = 6; t < v.size(); ++t)
    if (v[t] != 0 && name != "MassTable")
      g.fail(fmt::format("attribute {}[{}] = {}: particle type {} is not read by Orbita", name, t,
                         v[t], t));
  std::array<double, 6> out{};
  for (int t = 0; t < 6; ++t) {
    if (!(v[t] >= 0)) g.fail(fmt::format("attribute {}[{}] = {} is negative", name, t, v[t]));
    out[t] = v[t];
  }
  return out;
}

double optional_scalar(const h5::Group& g, const std::string& name, double fallback) {
  return g.has_attr(name) ? g.attr_doubles(name).at(0) : fallback;
}

}  // namespace

Header read_header(const h5::Group& root) {
  const h5::Group g = root.open_group("Header");
  Header h;
  const auto this_file = six(g, "NumPart_ThisFile");
  const auto total = six(g, "NumPart_Total");
  std::array<double, 6> high{};
  if (g.has_attr("NumPart_Total_HighWord")) high = six(g, "NumPart_Total_HighWord");
  for (int t = 0; t < 6; ++t) {
    h.this_file[t] = static_cast<std::uint64_t>(this_file[t]);
    h.total[t] = static_cast<std::uint64_t>(total[t]) + (static_cast<std::uint64_t>(high[t]) << 32);
  }
  h.mass_table = six(g, "MassTable");
  h.time = optional_scalar(g, "Time", 0.0);
  if (g.has_attr("BoxSize")) {
    const std::vector<double> box = g.attr_doubles("BoxSize");  // SWIFT: 3 entries
    if (box.empty()) g.fail("attribute BoxSize is empty");
    h.box_size = box[0];
  }
  h.files = static_cast<int>(optional_scalar(g, "NumFilesPerSnapshot", 1.0));
  if (h.files < 1)
    g.fail(fmt::format("attribute NumFilesPerSnapshot = {} is not positive", h.files));
  return h;
}

void check_not_cosmological(const h5::Group& root, const Header& h) {
  if (root.has("Cosmology")) {
    const h5::Group c = root.open_group("Cosmology");
    if (c.has_attr("Cosmological run") && c.attr_doubles("Cosmological run").at(0) != 0)
      c.fail(
          "attribute 'Cosmological run' is 1: a cosmological snapshot (comoving coordinates); "
          "Orbita has no comoving integration");
  }
  const h5::Group g = root.open_group("Header");
  const double omega0 = optional_scalar(g, "Omega0", 0.0);
  const double z = optional_scalar(g, "Redshift", 0.0);
  if (omega0 > 0 && ((h.time > 0 && h.time < 1) || z > 0))
    g.fail(fmt::format(
        "attributes Omega0 = {}, Time = {}, Redshift = {}: a cosmological initial condition "
        "(Time is the scale factor, coordinates comoving, velocities sqrt(a) dx/dt); Orbita has "
        "no comoving integration",
        omega0, h.time, z));
  if (optional_scalar(g, "Flag_Entropy_ICs", 0.0) != 0)
    g.fail(
        "attribute Flag_Entropy_ICs is set: InternalEnergy holds the entropy A = P/rho^gamma, "
        "which Orbita does not read; write the specific internal energy instead");
}

IcFormat detect_format(const h5::Group& root) {
  const h5::Group header = root.open_group("Header");
  if (header.has_attr("Code") && header.attr_string("Code") == "Orbita") return IcFormat::orbita;
  if (root.has("Code") || root.has("Cosmology")) return IcFormat::swift;
  if (root.has("Units") && root.open_group("Units").has_attr("Unit length in cgs (U_L)"))
    return IcFormat::swift;
  return IcFormat::gadget;
}

std::vector<std::filesystem::path> part_paths(const std::filesystem::path& path, int n) {
  static const std::regex numbered(R"((.*)\.(\d+)\.(hdf5|h5))");
  std::smatch m;
  const std::string name = path.filename().string();
  if (!std::regex_match(name, m, numbered))
    throw FileError(fmt::format(
        "{}: /Header NumFilesPerSnapshot = {}: a multi-file snapshot; name one of its parts "
        "(NAME.0.hdf5 ... NAME.{}.hdf5)",
        path.string(), n, n - 1));
  std::vector<std::filesystem::path> out;
  for (int k = 0; k < n; ++k) {
    auto p = path.parent_path() / fmt::format("{}.{}.{}", m[1].str(), k, m[3].str());
    if (!std::filesystem::exists(p))
      throw FileError(fmt::format("{}: part {} of {} of the snapshot is missing ({})",
                                  path.string(), k, n, p.string()));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace orbita::io::gadget

namespace orbita::io {

const char* format_name(IcFormat f) {
  switch (f) {
    case IcFormat::swift:
      return "SWIFT";
    case IcFormat::orbita:
      return "Orbita";
    case IcFormat::gadget:
      break;
  }
  return "GADGET";
}

}  // namespace orbita::io
