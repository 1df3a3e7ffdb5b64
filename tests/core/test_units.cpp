// Code units with G = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/core/config.hpp"
#include "orbita/core/units.hpp"

TEST(Units, SolarTimeUnitIsYearOver2Pi) {
  const auto u = orbita::UnitSystem::solar();
  // With G = 1, AU and Msun, one (sidereal, Gaussian) year is 2 pi time units: T = yr/2pi to the
  // accuracy of the Julian year against the Kepler year of a massless body at 1 AU (~1e-4).
  EXPECT_NEAR(u.time_cgs * 2 * M_PI / orbita::kYearS, 1.0, 2e-4);
  EXPECT_NEAR(u.display_time(2 * M_PI), 1.0, 2e-4);
  EXPECT_DOUBLE_EQ(u.to_cgs(orbita::dim::length), orbita::kAuCm);
  EXPECT_NEAR(u.to_cgs(orbita::dim::velocity), orbita::kAuCm / u.time_cgs, 1e-9 * 3e6);
  EXPECT_EQ(u.label(orbita::dim::velocity), "AU (yr/2pi)^-1");
  EXPECT_EQ(u.label(orbita::dim::none), "1");
}

TEST(Units, FromConfig) {
  auto c = orbita::Config::parse(
      "[units]\nsystem = \"custom\"\nlength_cgs = 1e10\nmass_cgs = 1e30\n", "u");
  const auto u = orbita::UnitSystem::from_config(c.root().section("units"));
  EXPECT_DOUBLE_EQ(u.time_cgs, std::sqrt(1e30 / (orbita::kGravityCgs * 1e30)));
  auto bad = orbita::Config::parse("[units]\nsystem = \"solr\"\n", "u");
  EXPECT_THROW(
      {
        orbita::UnitSystem::from_config(bad.root().section("units"));
        bad.finish();
      },
      orbita::ConfigError);
}
