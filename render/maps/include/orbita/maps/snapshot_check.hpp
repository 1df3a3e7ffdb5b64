#pragma once
// Damage a snapshot can carry although the HDF5 library read it without complaint (bytes flipped
// inside an uncompressed dataset, a dataset removed): the renderer skips such a snapshot, naming
// the reason, instead of letting one bad value spoil the view or colour range of the whole run.
#include <exception>
#include <string>

#include "orbita/io/snapshot.hpp"

namespace orbita::maps {

// Empty when `s` can be drawn; otherwise why not: a dataset of the gas or the point masses
// holding a non-finite value ("PartType0/Pressure has a non-finite value in row 17"), gas without
// Coordinates, Masses, SmoothingLength or Density, or a non-positive smoothing length; the same
// non-finite check for dark matter and stars (PartType1, PartType4), which need Coordinates and
// Masses.
std::string snapshot_damage(const io::Snapshot& s);

// The reason an exception from reading a snapshot gives: its message, preceded by its type when
// it is not one of Orbita's own (a library's exception escaping the reader, e.g.
// "std::length_error: vector::_M_default_append").
std::string exception_reason(const std::exception& e);

}  // namespace orbita::maps
