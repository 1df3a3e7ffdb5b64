// `orbita compare`: options parsed in cli.cpp, work done by orbita::compare.
#include "commands.hpp"
#include "orbita/compare/compare.hpp"

namespace orbita::app {

int compare_command(const CompareArgs& a) {
  compare::CompareOptions o;
  o.scene = a.scene;
  o.vary = a.vary;
  o.zip = a.zip;
  o.out = a.out;
  o.sets = a.sets;
  o.threads = a.threads;
  o.timeout = a.timeout;
  o.relative_timeout = a.relative_timeout;
  // The runs are `orbita run` processes of this executable.
  o.exe = "/proc/self/exe";
  o.command = a.command;
  const compare::CompareResult r = compare::run_compare(o);
  return r.failed > 0 ? 1 : 0;
}

}  // namespace orbita::app
