// The pieces of orbita compare that need no run: --vary parsing, the product, directory names,
// the lecture's default variants, the share of the cores and the generated ratios.
#include <gtest/gtest.h>

#include "orbita/compare/defaults.hpp"
#include "orbita/compare/runner.hpp"
#include "orbita/compare/sentences.hpp"
#include "orbita/compare/variants.hpp"
#include "orbita/core/errors.hpp"

namespace {

using namespace orbita::compare;

TEST(CompareVariants, ProductOfTwoAxesFirstSlowest) {
  const auto v = product({parse_vary("sph.kernel=cubic,wendland_c4"),
                          parse_vary("integrator.type = euler, leapfrog")});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].name, "sph.kernel=cubic,integrator.type=euler");
  EXPECT_EQ(v[1].name, "sph.kernel=cubic,integrator.type=leapfrog");
  EXPECT_EQ(v[3].name, "sph.kernel=wendland_c4,integrator.type=leapfrog");
  EXPECT_EQ(v[3].reference, v[0].name);
  EXPECT_TRUE(v[0].reference.empty());
}

TEST(CompareVariants, ListedSetPairsTheIthValuesOfEveryAxis) {
  const auto v = listed(
      {parse_vary("sph.kernel=gaussian,cubic,wendland_c4"), parse_vary("sph.eta=1.0,1.2,1.5")});
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].name, "sph.kernel=gaussian,sph.eta=1.0");
  EXPECT_EQ(v[2].name, "sph.kernel=wendland_c4,sph.eta=1.5");
  EXPECT_EQ(v[2].reference, v[0].name);
  ASSERT_EQ(v[1].assignments.size(), 2u);
  EXPECT_EQ(v[1].assignments[1].value, "1.2");
  EXPECT_THROW(listed({parse_vary("sph.kernel=gaussian,cubic"), parse_vary("sph.eta=1.2")}),
               orbita::InputError);
}

TEST(CompareVariants, ValuesSplitOutsideBracketsAndNamesAreSanitised) {
  const Axis a = parse_vary("bodies.1.position=[1, 0, 0],[2, 0, 0]");
  ASSERT_EQ(a.values.size(), 2u);
  EXPECT_EQ(a.values[1], "[2, 0, 0]");
  EXPECT_EQ(directory_name({{"output.dir", "a/b"}}), "output.dir=a_b");
  EXPECT_EQ(directory_name({{"x", "[1, 0]"}}), "x=_1,_0_");
  EXPECT_EQ(directory_name({}), "base");
  EXPECT_THROW(parse_vary("sph.kernel"), orbita::InputError);
  EXPECT_THROW(parse_vary("sph.kernel=cubic,"), orbita::InputError);
}

TEST(CompareVariants, GasDefaultsSkipTheBaseValues) {
  const Resolved base = {{"sph.kernel", "\"cubic\""},
                         {"sph.h_mode", "\"adaptive\""},
                         {"sph.force", "\"symmetric\""},
                         {"integrator.type", "\"leapfrog\""}};
  ASSERT_EQ(scene_kind(base), SceneKind::gas);
  const auto v = default_variants(SceneKind::gas, base);
  std::vector<std::string> names;
  for (const auto& x : v) names.push_back(x.name);
  EXPECT_EQ(names, (std::vector<std::string>{"base", "integrator.type=euler", "sph.force=lecture",
                                             "sph.h_mode=global", "sph.h_mode=evolved",
                                             "sph.kernel=gaussian", "sph.kernel=wendland_c4"}));
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_EQ(v[i].reference, "base");
}

TEST(CompareVariants, NbodyDefaultsSetAndRemoveTheKeysEachIntegratorNeeds) {
  const Resolved base = {{"nbody.integrator", "\"hybrid\""},
                         {"nbody.coordinates", "\"democratic_heliocentric\""},
                         {"nbody.encounter_hill_radii", "3.0"}};
  ASSERT_EQ(scene_kind(base), SceneKind::nbody);
  const auto v = default_variants(SceneKind::nbody, base);
  ASSERT_EQ(v.size(), 5u);  // base (hybrid), WH DH, WH Jacobi, WH Jacobi + corrector, IAS15
  EXPECT_EQ(v[1].name, "nbody.integrator=wh");
  EXPECT_EQ(v[1].reference, "base");
  const auto o = overrides(v[1], {"run.t_end=1"});
  EXPECT_EQ(o.front(), "run.t_end=1");  // the user's --set first
  EXPECT_NE(std::find(o.begin(), o.end(), "nbody.encounter_hill_radii="), o.end());
  EXPECT_EQ(v[3].name, "nbody.integrator=wh,nbody.coordinates=jacobi,nbody.corrector=11");
  EXPECT_EQ(v[3].reference, v[2].name);
  EXPECT_EQ(v[4].name, "nbody.integrator=ias15");
}

TEST(CompareRunner, PlanSharesTheCores) {
  EXPECT_EQ(plan(7, 0, 2).at_once, 2);
  EXPECT_EQ(plan(7, 0, 2).threads_each, 1);
  EXPECT_EQ(plan(3, 0, 8).at_once, 3);
  EXPECT_EQ(plan(3, 0, 8).threads_each, 2);
  EXPECT_EQ(plan(5, 4, 2).at_once, 1);  // --threads 4 on 2 cores: one at a time
  EXPECT_EQ(plan(5, 4, 2).threads_each, 4);
}

TEST(CompareSentences, RatiosSayWhichWay) {
  EXPECT_EQ(ratio_phrase(3.1e-2, 2.6e-4), "119x");
  EXPECT_EQ(ratio_phrase(2.6e-4, 3.1e-2), "1/119 of");
  EXPECT_EQ(ratio_phrase(1.001, 1.0), "within 0.5 % of");
  EXPECT_EQ(ratio_phrase(0, 0), "equal to");
}

}  // namespace
