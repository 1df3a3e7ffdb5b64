// --field names: the gas datasets in any case and the SPLASH-style aliases (field_names.hpp).
#include <gtest/gtest.h>

#include "orbita/core/errors.hpp"
#include "orbita/maps/field_names.hpp"

namespace orbita::maps {
namespace {

// The gas fields of an Orbita snapshot.
const std::vector<FieldEntry> kGas{{"Coordinates", 3},     {"Velocities", 3},  {"Masses", 1},
                                   {"SmoothingLength", 1}, {"Density", 1},     {"Pressure", 1},
                                   {"InternalEnergy", 1},  {"Acceleration", 3}};

std::string message(const std::vector<FieldEntry>& gas, const std::string& name) {
  try {
    resolve_field(gas, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(FieldNames, DatasetNamesMatchInAnyCase) {
  for (const char* s : {"Density", "density", "DENSITY", "dEnSiTy"})
    EXPECT_EQ(resolve_field(kGas, s), "Density") << s;
  EXPECT_EQ(resolve_field(kGas, "internal_energy"), "InternalEnergy");
  EXPECT_EQ(resolve_field(kGas, "smoothing-length"), "SmoothingLength");
  EXPECT_EQ(resolve_field(kGas, "velocities.X"), "Velocities.x");
  EXPECT_EQ(resolve_field(kGas, "VELOCITIES.NORM"), "Velocities.norm");
}

TEST(FieldNames, SplashAliasesNameEveryField) {
  const std::vector<std::pair<const char*, const char*>> cases{{"rho", "Density"},
                                                               {"RHO", "Density"},
                                                               {"dens", "Density"},
                                                               {"u", "InternalEnergy"},
                                                               {"utherm", "InternalEnergy"},
                                                               {"h", "SmoothingLength"},
                                                               {"hsml", "SmoothingLength"},
                                                               {"P", "Pressure"},
                                                               {"p", "Pressure"},
                                                               {"pressure", "Pressure"},
                                                               {"m", "Masses"},
                                                               {"mass", "Masses"},
                                                               {"v.x", "Velocities.x"},
                                                               {"vel.y", "Velocities.y"},
                                                               {"velocity.z", "Velocities.z"},
                                                               {"v.norm", "Velocities.norm"},
                                                               {"vx", "Velocities.x"},
                                                               {"VZ", "Velocities.z"},
                                                               {"speed", "Velocities.norm"},
                                                               {"ax", "Acceleration.x"},
                                                               {"acc.norm", "Acceleration.norm"},
                                                               {"a.y", "Acceleration.y"},
                                                               {"x", "Coordinates.x"},
                                                               {"pos.z", "Coordinates.z"},
                                                               {"r.norm", "Coordinates.norm"}};
  for (const auto& [alias, field] : cases) EXPECT_EQ(resolve_field(kGas, alias), field) << alias;
  // Every alias of the table names a field an Orbita snapshot has.
  for (const auto& [alias, field] : field_aliases()) {
    bool found = false;
    for (const auto& f : kGas) found = found || f.name == field;
    EXPECT_TRUE(found) << alias << " -> " << field;
  }
}

TEST(FieldNames, VectorsNeedAComponentAndScalarsNone) {
  EXPECT_NE(message(kGas, "vel").find("'Velocities' is a vector: use Velocities.x"),
            std::string::npos);
  EXPECT_NE(message(kGas, "rho.x").find("'Density' is a scalar"), std::string::npos);
}

TEST(FieldNames, UnknownNameListsFieldsAndAliasesAndSuggests) {
  const std::string m = message(kGas, "densty");
  EXPECT_NE(m.find("gas has no field 'densty'"), std::string::npos) << m;
  EXPECT_NE(m.find("available: Coordinates, Velocities, Masses"), std::string::npos) << m;
  EXPECT_NE(m.find("rho, dens = Density"), std::string::npos) << m;
  EXPECT_NE(m.find("P, pr, pres = Pressure"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'Density'?"), std::string::npos) << m;
  // A misspelt alias is suggested as the field it stands for, with its component.
  EXPECT_NE(message(kGas, "velo.x").find("did you mean 'Velocities.x'?"), std::string::npos);
  EXPECT_EQ(message(kGas, "Temperature").find("did you mean"), std::string::npos);
}

TEST(FieldNames, AliasesOnlyReachFieldsTheGasHas) {
  const std::vector<FieldEntry> gas{{"Coordinates", 3},
                                    {"Masses", 1},
                                    {"Density", 1},
                                    {"SmoothingLength", 1},
                                    {"Temperature", 1}};
  EXPECT_EQ(resolve_field(gas, "temperature"), "Temperature");
  const std::string m = message(gas, "P");
  EXPECT_NE(m.find("gas has no field 'P'"), std::string::npos) << m;
  EXPECT_EQ(m.find("Pressure"), std::string::npos) << m;
}

TEST(FieldNames, CanonicalNamesWithoutASnapshot) {
  EXPECT_EQ(canonical_field("rho"), "Density");
  EXPECT_EQ(canonical_field("density"), "Density");
  EXPECT_EQ(canonical_field("vx"), "Velocities.x");
  EXPECT_EQ(canonical_field("Temperature"), "Temperature");  // unknown: unchanged
  EXPECT_EQ(canonical_field("vel"), "vel");                  // vector without a component
}

}  // namespace
}  // namespace orbita::maps
