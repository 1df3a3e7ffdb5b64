#pragma once
// The variants of an `orbita compare`: each one the base scene with a few keys set (or removed).
//   --vary key=v1,v2,...   one axis; several --vary form the cartesian product of their values,
//                          or with --zip a listed set (the i-th values of every axis together);
//   no --vary              the lecture's comparisons for the kind of scene (defaults.hpp).
#include <string>
#include <vector>

namespace orbita::compare {

// One scene key of a variant; an empty value removes the key (Config::set's "key=").
struct Assignment {
  std::string key, value;
};

// The values of one --vary: every variant of the axis sets `key` to one of them.
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

struct Variant {
  std::string name;               // its run directory: "integrator.type=euler"; "base"
  std::vector<Assignment> shown;  // the values that define it (named, shown in the table)
  std::vector<Assignment>
      assignments;        // every key it sets or removes (shown and the keys they need)
  std::string reference;  // name of the row it is compared with ("" for none)
  std::string key;        // the key its comparison is about (lecture slide), or ""
  bool base = false;      // the scene as written (with the --set options)
  std::string skipped;    // why it is not run (a default variant the scene refuses)
};

// "key=v1,v2" -> Axis. Commas inside [...] or quotes do not split. Throws InputError for a
// missing '=', an empty key or no values.
Axis parse_vary(const std::string& arg);

// The cartesian product of the axes, the first axis varying slowest; the first variant is the
// reference of the others.
std::vector<Variant> product(const std::vector<Axis>& axes);

// The listed set (--zip): variant i sets the i-th value of every axis; the first variant is the
// reference of the others. Throws InputError when the axes have different numbers of values.
std::vector<Variant> listed(const std::vector<Axis>& axes);

// "a=1,b=x": the shown values joined by ',', with '/' and other characters a directory name
// should not hold replaced by '_'. "base" when there are none.
std::string directory_name(const std::vector<Assignment>& shown);

// The --set list of a variant: the user's first, then the variant's own ("key=" for removals).
std::vector<std::string> overrides(const Variant& v, const std::vector<std::string>& user_sets);

}  // namespace orbita::compare
