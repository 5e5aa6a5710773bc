// Deposition by pouring (SPEC section 1): discs fall one at a time into the
// container, roll over the discs they hit and come to rest on the floor, on
// two discs, or on a disc and a side wall.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "pourpack/container.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/trace.hpp"

namespace pourpack {

enum class Method {
    Exact,  ///< event-driven, closed-form contacts (the default)
    Step,   ///< the paper's stepped fall by dy, kept as a reference
    /// Random sequential addition: uniform random places, rejected on
    /// overlap, no gravity (loose packings; deposition/rsa.hpp).
    Rsa,
};

/// Particles [first, first + count) as placed, final; the arrays are valid
/// only during the call (DepositionOptions::on_placed).
struct PlacedBlock {
    std::size_t first = 0;
    std::size_t count = 0;
    const double* x = nullptr;
    const double* y = nullptr;
    const double* z = nullptr;  ///< 3D only
    const double* r = nullptr;
};

/// Streaming (issue 15, DepositionOptions::evictable): the particles with
/// ids below `before` can never be reached by a later drop, and `floor` is at
/// or below every other particle placed and every one to come.
struct Evictable {
    std::uint64_t before = 0;
    double floor = 0.0;
};

struct DepositionOptions {
    Container box;
    RadiusDistribution radii = RadiusDistribution::mono(7.0);
    std::uint64_t seed = 1;
    /// Stop after this many consecutive discards (a disc whose resting
    /// position pokes above the lid; with rsa, a disc that overlaps one).
    std::uint64_t max_failures = 1000;
    /// Stop once this many discs are placed; 0 = fill until max_failures.
    std::uint64_t count = 0;
    Method method = Method::Exact;
    /// Rsa only: stop once the packing fraction reaches this, 0 < target < 1;
    /// 0 = no target.
    double target_fraction = 0.0;
    /// Step of the stepped method; 0 means 0.01 * Rmin.
    double dy = 0.0;
    /// Set overlap: discs touch at rho_i + rho_j, rho = sqrt(r^2 - neck^2)
    /// (contacts.hpp); 0 <= neck < Rmin. Exact method only.
    double neck = 0.0;
    /// Rolling friction (docs/containers.md, "Rolling friction"), in
    /// degrees, 0 <= angle < 90: a particle also rests where up lies within
    /// this angle of the cone of its contact normals, so a roll stops where
    /// its path is no steeper. 0: frictionless, today's rule exactly.
    /// The exact method only.
    double rolling_angle = 0.0;
    /// Called now and then with (placed, attempts); may be empty.
    std::function<void(std::uint64_t, std::uint64_t)> progress;
    /// Discs (0-based placement indices) whose paths to record, see
    /// Deposition::traces(). Exact method only.
    std::vector<std::uint64_t> trace;
    /// Called with the placed particles, in order, block by block while the
    /// deposition runs (random sequential addition: at its end), the last
    /// block at its end: a consumer finds the contacts and writes the files
    /// meanwhile (packing_stream.hpp). May be empty.
    std::function<void(const PlacedBlock&)> on_placed;
    /// false (with on_placed): the packing keeps only the particles not yet
    /// handed over, so that the consumer's copy is the only whole one;
    /// Deposition::packing() then holds the box and no particles at the end.
    bool keep_particles = true;
    /// Streaming: asked after each block handed to on_placed; the exact
    /// engines then forget what it allows (their records and grid rows), so
    /// that their memory follows the surface, not the count. Results do not
    /// change. The consumer decides (packing_stream.hpp); may be empty.
    std::function<Evictable()> evictable;
};

struct DepositionStats {
    std::uint64_t attempts = 0;   ///< discs drawn
    std::uint64_t discards = 0;   ///< discs that would have poked above the lid
    std::uint64_t locked = 0;     ///< discs that came to rest only because no roll was free
    std::uint64_t events = 0;     ///< fall and roll segments computed
    /// 3D: exact balances rolled off (SPEC section 6 item 4: dead-centre
    /// landings, the 2:1 coincidence); 0 in 2D.
    std::uint64_t balances = 0;
    /// Rsa: the last run of consecutive rejections: the one that stopped the
    /// run (= max_failures), else the one before the last particle placed.
    std::uint64_t last_rejections = 0;
};

/// Checks the options; throws InputError naming the bad value.
void check_options(const DepositionOptions& options);

class Deposition {
public:
    explicit Deposition(DepositionOptions options);

    /// Runs the deposition (again from scratch if called twice).
    void compute();

    const Packing& packing() const noexcept { return packing_; }
    const DepositionStats& stats() const noexcept { return stats_; }
    const DepositionOptions& options() const noexcept { return options_; }
    /// The paths of the discs asked for in options().trace that were placed,
    /// in placement order.
    const std::vector<DiscTrace>& traces() const noexcept { return traces_; }

private:
    DepositionOptions options_;
    Packing packing_;
    DepositionStats stats_;
    std::vector<DiscTrace> traces_;
};

}  // namespace pourpack
