// Independent checks of a packing and its contact matrix (SPEC section 5).
// Uses only the final geometry and a brute-force-free sweep of its own, never
// the deposition engine's structures.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

struct ValidationOptions {
    /// Contact gap of the matrix (absolute), as used to write it.
    double eps = 0.0;
    /// Set overlap of the packing: discs touch at rho_i + rho_j
    /// (contact_radius in contacts.hpp); 0 for hard discs.
    double neck = 0.0;
    /// Relative tolerance for overlaps, containment and stability, in units
    /// of Rmax.
    double tolerance = 1e-9;
    /// If set, the radii are checked against this distribution (range, and a
    /// Kolmogorov-Smirnov test for continuous ones).
    const RadiusDistribution* radii = nullptr;
    /// With the radii: the run's seed and its number of attempts, when known
    /// (a packing of pourpack's). Then the check is exact: the radii drawn by
    /// attempts 1..attempts are recomputed from the seed, the placed radii
    /// must be a subsequence of them (discarded attempts are the gaps), and
    /// the Kolmogorov-Smirnov test runs on all attempts' radii, which discards
    /// do not bias (a full lid refuses mostly the larger discs).
    bool draws_known = false;
    std::uint64_t seed = 0;
    std::uint64_t attempts = 0;
};

struct ValidationReport {
    struct Check {
        std::string name;     ///< e.g. "inside", "overlap", "stable", "matrix", "radii"
        std::size_t failures = 0;
        std::vector<std::string> examples;  ///< first few failures, human-readable
    };
    std::vector<Check> checks;

    bool ok() const noexcept {
        for (const auto& c : checks)
            if (c.failures) return false;
        return true;
    }
};

ValidationReport validate(const Packing& packing, const ContactGraph& matrix,
                          const ValidationOptions& options);

}  // namespace pourpack
