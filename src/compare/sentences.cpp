#include "orbita/compare/sentences.hpp"

#include <fmt/format.h>

#include <cmath>

namespace orbita::compare {

namespace {

std::string label(const Row& r) {
  return r.variant.base ? std::string("the base scene") : r.variant.name;
}

// "X's <what> (a) is <ratio> Y's (b)".
std::string compare_clause(const std::string& what, double a, double b, const std::string& ref) {
  return fmt::format("{} ({}) is {} {}'s ({})", what, sci(a), ratio_phrase(a, b), ref, sci(b));
}

void fill_sentences(std::vector<Row>& rows);

}  // namespace

std::string ratio_phrase(double a, double b) {
  if (!(a >= 0) || !(b >= 0)) return "not comparable with";
  if (a == b) return "equal to";
  if (b == 0) return "above (the other is 0)";
  if (a == 0) return "below (it is 0)";
  const double r = a / b;
  if (r > 0.995 && r < 1.005) return "within 0.5 % of";
  if (r >= 1) return fmt::format("{:.3g}x", r);
  return fmt::format("1/{:.3g} of", 1 / r);
}

void write_sentences(std::vector<Row>& rows) {
  fill_sentences(rows);
  for (Row& r : rows)
    if (!r.sentence.empty() && r.sentence[0] >= 'a' && r.sentence[0] <= 'z' &&
        r.sentence.compare(0, r.variant.name.size(), r.variant.name) != 0)
      r.sentence[0] = static_cast<char>(r.sentence[0] - 'a' + 'A');
}

namespace {

void fill_sentences(std::vector<Row>& rows) {
  for (Row& r : rows) {
    if (!r.variant.skipped.empty()) {
      r.sentence = "Not run: the scene refuses this variant (" + r.variant.skipped + ").";
      continue;
    }
    if (!r.measures) {
      r.sentence = "No numbers: " + r.problem;
      continue;
    }
    const Measures& m = *r.measures;
    const std::string stopped =
        r.run.stopped ? fmt::format(
                            "Stopped by the time limit at t = {:.6g}: its numbers cover "
                            "0 <= t <= {:.6g}. ",
                            m.t_final, m.t_final)
                      : std::string();
    const Row* ref = nullptr;
    for (const Row& o : rows)
      if (o.variant.name == r.variant.reference && o.measures) ref = &o;
    std::string s;
    if (!ref) {
      s = fmt::format("{}: max energy error {}, final {}, after {} steps in {:.2f} s{}.", label(r),
                      sci(m.energy_max), sci(m.energy_final), m.steps, r.run.wall_seconds,
                      m.solution == Solution::none ? std::string()
                      : m.solution == Solution::kepler
                          ? fmt::format(", Kepler position error {}", sci(m.analytic_error))
                          : fmt::format(", L1 density error {}", sci(m.analytic_error)));
      if (!r.variant.reference.empty())
        s += " Its reference row (" + r.variant.reference + ") has no numbers.";
      r.sentence = stopped + s;
      continue;
    }
    const Measures& q = *ref->measures;
    const std::string rl = label(*ref);
    s = label(r) + "'s " + compare_clause("max energy error", m.energy_max, q.energy_max, rl);
    if (m.solution != Solution::none && q.solution == m.solution) {
      const std::string what = m.solution == Solution::kepler
                                   ? "position error against the Kepler orbit"
                                   : "L1 density error";
      s += "; its " + compare_clause(what, m.analytic_error, q.analytic_error, rl);
    }
    if (r.variant.key == "sph.force")
      s += "; its " + compare_clause("momentum error", m.momentum, q.momentum, rl);
    s += fmt::format("; it took {:.2f} s and {} steps against {:.2f} s and {} steps.",
                     r.run.wall_seconds, m.steps, ref->run.wall_seconds, q.steps);
    r.sentence = stopped + s;
  }
}

}  // namespace

}  // namespace orbita::compare
