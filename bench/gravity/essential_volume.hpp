#pragma once
// bench_gravity --essential: what locally essential sets import (essential_volume.cpp).

// Prints, for Plummer spheres of 1e4 to 1e6 particles cut into two halves at x = 0, what one
// half's tree exports to the other half's target boxes: particles, nodes and the sources they
// make (5 point masses per node), against the half's particle count.
void print_essential_volumes(double theta);
