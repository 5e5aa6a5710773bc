// Percolation on a contact network (docs/percolation.md), 2D or 3D, walls or
// periodic sides, one header per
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
// nodes past them, wall.hpp: floor, left, right, lid in 2D; floor, left,
// right, front, back, lid in 3D). Walls are terminals, never occupied or
// removed, and never conduct: a cluster *touches* a wall when one of its
// discs has a contact with it, and a cluster spans vertically when it
// touches both the floor and the lid (horizontally: left and right; depth:
// front and back). So any graph works, lattices included; positions
// (NetworkGeometry) are needed for the fractal dimension and for periodic
// sides, where spanning a side axis means wrapping around the box.
#pragma once

#include "pourpack/percolation/conduction.hpp"
#include "pourpack/percolation/direction.hpp"
#include "pourpack/percolation/fractal.hpp"
#include "pourpack/percolation/network.hpp"
#include "pourpack/percolation/newman_ziff.hpp"
