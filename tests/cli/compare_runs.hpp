#pragma once
// Checks that two run directories end in the same state: the last snapshot's time and every
// particle dataset, and the time series row for row, compared bit for bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"

namespace orbita_test {

inline void expect_same_group(const orbita::io::ParticleGroup& a,
                              const orbita::io::ParticleGroup& b, const std::string& label) {
  EXPECT_EQ(a.ids, b.ids) << label;
  ASSERT_EQ(a.fields.size(), b.fields.size()) << label;
  for (const auto& f : a.fields) {
    const auto* g = b.find(f.info.name);
    ASSERT_NE(g, nullptr) << label << " " << f.info.name;
    EXPECT_EQ(f.values, g->values) << label << " " << f.info.name;
  }
}

inline void expect_same_final_state(const std::filesystem::path& a_dir,
                                    const std::filesystem::path& b_dir) {
  const auto a = orbita::io::read_snapshot(orbita::io::list_snapshots(a_dir).back());
  const auto b = orbita::io::read_snapshot(orbita::io::list_snapshots(b_dir).back());
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.step, b.step);
  expect_same_group(a.gas, b.gas, "gas");
  expect_same_group(a.points, b.points, "point masses");
  const auto ta = orbita::io::read_timeseries(a_dir / "timeseries.h5");
  const auto tb = orbita::io::read_timeseries(b_dir / "timeseries.h5");
  ASSERT_EQ(ta.rows.size(), tb.rows.size());
  for (std::size_t r = 0; r < ta.rows.size(); ++r) {
    EXPECT_EQ(ta.rows[r].time, tb.rows[r].time) << r;
    EXPECT_EQ(ta.rows[r].total(), tb.rows[r].total()) << r;
  }
}

}  // namespace orbita_test
