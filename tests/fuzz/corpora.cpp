// The cases of the two corpora: scenes through `check` and a bounded `run`; damaged snapshots
// through `info`, `render` (alone and among good snapshots) and `run --resume`.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "orbita/core/errors.hpp"
#include "orbita/io/seal.hpp"
#include "orbita_fuzz.hpp"
#include "scene_corpus.hpp"
#include "snapshot_corpus.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ORBITA_FUZZ_ASAN_FEATURE 1
#endif
#endif

namespace orbita_fuzz {

namespace fs = std::filesystem;

bool sanitized_build() {
#if defined(ORBITA_FUZZ_ASAN) || defined(__SANITIZE_ADDRESS__) || defined(ORBITA_FUZZ_ASAN_FEATURE)
  return true;
#else
  return false;
#endif
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string three(int i) {
  std::string s = std::to_string(i);
  return std::string(s.size() < 3 ? 3 - s.size() : 0, '0') + s;
}

// check SCENE, then (if it passes) a three-step run of it.
Case scene_case(const std::string& name, const std::string& what, const fs::path& dir,
                const std::string& text, const std::vector<std::string>& sets) {
  Case c;
  c.name = name;
  c.kind = "check";
  c.mutation = what;
  c.input = dir / "scene.toml";
  c.dir = std::make_shared<CaseDir>(dir, [input = c.input, text] { write_text(input, text); });
  c.args = {"check", c.input.string()};
  c.args.insert(c.args.end(), sets.begin(), sets.end());
  c.then = [c](int code) -> std::optional<Case> {
    if (code != 0) return std::nullopt;
    Case r = c;
    r.kind = "run";
    r.then = nullptr;
    r.args = {"run", c.input.string()};
    std::vector<std::string> extra(c.args.begin() + 2, c.args.end());
    r.args.insert(r.args.end(), extra.begin(), extra.end());
    for (const char* a : {"--set", "run.max_steps=3", "--threads", "1", "--out"})
      r.args.push_back(a);
    r.args.push_back((c.dir->path() / "out").string());
    return r;
  };
  return c;
}

}  // namespace

void run_scene_corpus(const Options& o, Runner& runner) {
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(o.source / "scenes"))
    if (e.path().extension() == ".toml") scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  std::vector<Case> cases;
  Rng rng(o.seed);
  // The mutation kind rotates across the scenes (it continues from one scene to the next), so
  // that fewer mutants per scene than kinds still try every kind on several scenes.
  int kind = 0;
  for (const auto& scene : scenes) {
    const std::string name = scene.stem().string();
    const std::string base = small_base(name, read_text(scene));
    const fs::path dir = o.work / name;
    Case b = scene_case("scene/" + name + "/base", "none (the small base scene)", dir / "base",
                        base, {});
    auto then = b.then;
    b.then = [then, name, &runner](int code) {
      if (code != 0) ++runner.notes()["BASE SCENE REJECTED: " + name];
      return then(code);
    };
    cases.push_back(b);
    for (int i = 0; i < o.per_scene; ++i) {
      Mutant m = mutate_scene(base, kind++, rng);
      cases.push_back(scene_case("scene/" + name + "/" + three(i), m.what, dir / three(i), m.text,
                                 m.extra_args));
    }
  }
  std::cout << cases.size() << " scene cases (" << scenes.size() << " scenes)\n" << std::flush;
  runner.run(std::move(cases));
}

namespace {

struct BaseRun {
  std::string name;
  std::string scene;
  std::vector<std::string> sets;
  int max_steps;
};

// The base runs whose newest snapshot is damaged: SPH with a checkpoint, N-body, gas with planets.
const std::vector<BaseRun> kBases{
    {"sod", "sod.toml", {"setup.n_particles=500"}, 4},
    {"two_body", "two_body.toml", {}, 40},
    {"disc_two_planets", "disc_two_planets.toml", {"setup.n_particles=300"}, 3}};

std::vector<std::string> run_args(const Options& o, const BaseRun& b, const fs::path& out,
                                  int steps) {
  std::vector<std::string> a{"run", (o.source / "scenes" / b.scene).string()};
  for (const auto& s : b.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--set", "run.max_steps=" + std::to_string(steps), "--threads", "1", "--out",
                     out.string()});
  return a;
}

void copy_run(const fs::path& from, const fs::path& to, const fs::path& damaged) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from))
    if (e.is_regular_file() && e.path().extension() == ".h5")
      fs::copy_file(e.path(), to / e.path().filename());
  fs::copy_file(damaged, to / damaged.filename(), fs::copy_options::overwrite_existing);
}

std::vector<Case> damaged_cases(const Options& o, const BaseRun& b, const fs::path& run_dir,
                                const fs::path& newest, const Damage& d, const fs::path& dir,
                                bool render, Runner& runner) {
  const fs::path file = dir / "alone" / newest.filename();
  auto cd = std::make_shared<CaseDir>(dir, [=] {
    fs::create_directories(file.parent_path());
    fs::copy_file(newest, file);
    d.apply(file);
    copy_run(run_dir, dir / "among", file);
    copy_run(run_dir, dir / "resume", file);
  });
  Case c;
  c.dir = cd;
  c.mutation = b.name + " " + newest.filename().string() + ": " + d.what;
  c.input = file;
  const std::string id = "snapshot/" + b.name + "/" + dir.filename().string();
  std::vector<Case> out;
  auto add = [&](const std::string& kind, std::vector<std::string> args) {
    Case k = c;
    k.name = id + "/" + kind;
    k.kind = kind;
    k.args = std::move(args);
    k.then = [&runner, kind](int code) -> std::optional<Case> {
      ++runner.notes()[kind + ": exit " + std::to_string(code)];
      return std::nullopt;
    };
    out.push_back(std::move(k));
  };
  add("info", {"info", file.string()});
#ifdef ORBITA_FUZZ_HAVE_RENDER
  if (render) {
    const std::vector<std::string> fast{"--resolution", "16", "--no-vtk"};
    std::vector<std::string> alone{"render", (dir / "alone").string()},
        among{"render", (dir / "among").string()};
    alone.insert(alone.end(), fast.begin(), fast.end());
    among.insert(among.end(), fast.begin(), fast.end());
    add("render alone", alone);
    add("render among good", among);
  }
#else
  (void)render;
#endif
  auto resume = run_args(o, b, dir / "resume", b.max_steps + 3);
  resume.push_back("--resume");
  add("resume", resume);
  return out;
}

}  // namespace

void run_snapshot_corpus(const Options& o, Runner& runner) {
  Rng rng(o.seed);
  std::vector<Case> cases;
  std::size_t files = 0;
  for (const auto& b : kBases) {
    Case base;
    base.name = "base run " + b.name;
    base.kind = "base run";
    base.mutation = "none";
    base.dir = std::make_shared<CaseDir>(o.work / b.name / "base");
    base.dir->keep();
    const fs::path run_dir = base.dir->path() / "run";
    base.args = run_args(o, b, run_dir, b.max_steps);
    int code = -1;
    if (runner.run_one(base, &code) != Verdict::exit0) {
      ++runner.notes()["BASE RUN FAILED: " + b.name];
      continue;
    }
    const auto snaps = [&] {
      std::vector<fs::path> s;
      for (const auto& e : fs::directory_iterator(run_dir))
        if (e.path().filename().string().rfind("snapshot_", 0) == 0) s.push_back(e.path());
      std::sort(s.begin(), s.end());
      return s;
    }();
    if (snaps.size() < 2) throw std::runtime_error("base run " + b.name + " wrote < 2 snapshots");
    const fs::path newest = snaps.back();
    const std::size_t structural = static_cast<std::size_t>(o.per_snapshot) * 2 / 3;
    const int bytes = o.per_snapshot - static_cast<int>(structural);
    auto damages = byte_damages(fs::file_size(newest), bytes / 2, bytes - bytes / 2, rng);
    auto more = structural_damages(newest, structural, rng);
    // Edited through libhdf5, the copy no longer matches its seal and would be refused before
    // any of its structure is read: re-sealed, it reaches the reader's own checks (missing or
    // misshapen datasets, bad values). Byte damage keeps the stale seal (tests/io/test_seal.cpp).
    for (auto& d : more)
      d.apply = [edit = d.apply](const fs::path& f) {
        edit(f);
        try {
          orbita::io::reseal(f);
        } catch (const orbita::FileError&) {  // the edit removed what made it an Orbita file
        }
      };
    damages.insert(damages.end(), more.begin(), more.end());
    int k = 0;
    for (const auto& d : damages) {
      const bool render =
          k % o.render_every == 0 || d.what.find("zero particles") != std::string::npos;
      auto c = damaged_cases(o, b, run_dir, newest, d, o.work / b.name / three(k), render, runner);
      ++k;
      ++files;
      for (auto& x : c) cases.push_back(std::move(x));
    }
  }
  std::cout << files << " damaged snapshots, " << cases.size() << " cases\n" << std::flush;
  runner.run(std::move(cases));
  // The base runs stay only while a failing case may need them.
  if (runner.failures() == 0)
    for (const auto& b : kBases) fs::remove_all(o.work / b.name / "base");
}

}  // namespace orbita_fuzz
