// Percolation on a contact network (docs/percolation.md), one header per
// concept:
//   percolation/direction.hpp    the directions a cluster spans in
//   percolation/newman_ziff.hpp  site and bond percolation, thresholds, curves,
//                                cluster sizes (class Percolation)
//   percolation/fractal.hpp      the fractal dimension of a cluster
//   percolation/conduction.hpp   conduction through discs chosen by radius
//   percolation/network.hpp      subgraphs and lid contacts of the top zone
// This header includes them all.
//
// The network is a ContactGraph: n discs (nodes 0..n-1) and the walls (the
// nodes past them, wall.hpp: floor, left, right, lid in 2D). Walls are
// terminals, never occupied or removed, and never conduct: a cluster
// *touches* a wall when one of its discs has a contact with it, and a cluster
// spans vertically when it touches both the floor and the lid (horizontally:
// both side walls). So any graph works, lattices included; positions are
// needed only for the fractal dimension.
#pragma once

#include "pourpack/percolation/conduction.hpp"
#include "pourpack/percolation/direction.hpp"
#include "pourpack/percolation/fractal.hpp"
#include "pourpack/percolation/network.hpp"
#include "pourpack/percolation/newman_ziff.hpp"
