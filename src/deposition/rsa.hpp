// Random sequential addition (`generate --method rsa`): particles at uniform
// random places, each kept unless it overlaps one placed before, no gravity,
// no motion. It makes loose packings (no contacts, no stability) up to a
// target packing fraction, a particle count, or K consecutive rejections,
// which approaches the jamming limit (about 0.547 for discs, 0.384 for
// spheres) only slowly. docs/algorithm.md, "Random sequential addition".
#pragma once

#include "pourpack/deposition.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::detail {

/// The checks that only the rsa method makes (called by check_options): a
/// closed box (a height), no neck, no trace. InputError naming the value.
void check_rsa_options(const DepositionOptions& options);

/// Runs random sequential addition, 2D or 3D by options.box.dimension, into
/// `packing` (which holds the box) and `stats`. Attempt k draws from its own
/// stream derive_seed(seed, k): the radius first (as every method does, so
/// validate's radii check applies), then the centre's coordinates in axis
/// order, each uniform on [r, E - r] (on [0, E) along a periodic axis).
void run_rsa(const DepositionOptions& options, Packing& packing, DepositionStats& stats);

}  // namespace pourpack::detail
