#pragma once
// Profiles of the compared gas runs against the analytic solution: per variant the binned mean of
// a quantity over the particles of its last snapshot, and the exact solution on a fine grid.
//   Sod:      density, x velocity, pressure against x (100 bins over the particles' x range)
//   Sedov:    density against r (60 bins over [0, max r])
//   toy star: density against x (40 bins over the particles' x range)
#include <filesystem>
#include <string>
#include <vector>

namespace orbita::compare {

struct Curve {
  std::string name;
  std::vector<double> x, y;
};

struct ProfileChart {
  std::string quantity, x_label, y_label;
  double time = 0;            // of the exact solution (the first run's last snapshot)
  std::vector<Curve> curves;  // one per run, then "exact"
};

struct ProfileRun {
  std::string name;
  std::filesystem::path snapshot;
};

// Empty when the runs have no analytic gas solution. Reads each snapshot once.
std::vector<ProfileChart> profile_charts(const std::vector<ProfileRun>& runs);

}  // namespace orbita::compare
