// Independent checks of a packing and its contact matrix (SPEC section 5):
// discs (2D) and spheres (3D, SPEC section 6), with side walls or periodic
// side boundaries (SPEC section 7). Uses only the final geometry and a cell
// grid of its own, never the deposition engines' structures nor
// ContactGraph::build.
//
// The checks, in report order:
//   inside   every particle within the box (within tolerance * Rmax); along
//            a periodic axis the centre lies in [0, L) and there is no wall;
//   overlap  no two particles closer than rho_i + rho_j - tolerance * Rmax
//            (minimum image when periodic);
//   stable   every particle touches the floor, or is held up by particles
//            placed before it and side walls (within eps + tolerance * Rmax):
//            in 2D two normals whose cone holds the upward direction, in 3D
//            the upward direction strictly inside the cone of the normals
//            (detail::is_supported_3d with the sphere engine's tolerance);
//            with rolling friction (rolling_angle), also up within that
//            angle of the cone;
//   matrix   exactly the pairs within rho_i + rho_j + eps and the walls
//            within eps (no side walls when periodic), of a graph of the
//            packing's dimension;
//   radii    (with a distribution) the radii follow it.
// Without a placement order (a packing from elsewhere) "stable" is not
// checked, and "matrix" is not when the contacts were found from the geometry.
// A packing made without gravity (random sequential addition) has nothing to
// rest on: "stable" does not apply to it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <optional>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

struct ValidationOptions {
    /// Contact gap of the matrix (absolute), as used to write it.
    double eps = 0.0;
    /// Set overlap of the packing: particles touch at rho_i + rho_j
    /// (contact_radius in contacts.hpp); 0 for hard discs and spheres.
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
    /// do not bias (a full lid refuses mostly the larger discs). The same in
    /// 2D and 3D: an attempt's first draw is its radius.
    bool draws_known = false;
    std::uint64_t seed = 0;
    std::uint64_t attempts = 0;
    /// The particles are in their placement order (a packing of pourpack's).
    /// A packing from elsewhere has none: "stable" is then reported as not
    /// checked rather than failed.
    bool placement_order = true;
    /// The matrix was read from a file. Contacts found from the geometry
    /// would agree with it by construction: "matrix" is then not checked.
    bool matrix_from_file = true;
    /// The packing was made with gravity (pouring). False for random
    /// sequential addition (`generate --method rsa`, summary.json
    /// "method": "rsa"): "stable" is then not applicable (rsa).
    bool gravity = true;
    /// Rolling friction of the pour, degrees (summary.json
    /// "parameters.rolling_angle"; 0: none): "stable" then also accepts a
    /// particle whose upward direction lies within this angle of the cone of
    /// its support normals (geometry/support.hpp, within_rolling_angle).
    double rolling_angle = 0.0;
};

struct ValidationReport {
    struct Check {
        std::string name;     ///< e.g. "inside", "overlap", "stable", "matrix", "radii"
        std::size_t failures = 0;
        std::vector<std::string> examples;  ///< first few failures, human-readable
        std::string not_checked;  ///< non-empty: the check did not apply, and why
        /// With not_checked: the check does not apply to this kind of packing
        /// at all ("stable" of an rsa packing), rather than could not be made.
        bool not_applicable = false;
    };
    std::vector<Check> checks;

    bool ok() const noexcept {
        for (const auto& c : checks)
            if (c.failures) return false;
        return true;
    }
};

/// What validation takes from a packing's summary.json: the size
/// distribution to check the radii against, the seed and attempts that make
/// that check exact, and whether the packing was made with gravity (not for
/// `--method rsa`). The command line and the Python module both read a
/// summary this one way.
struct SummaryChecks {
    std::optional<RadiusDistribution> radii;
    std::string radii_not_checked;  ///< why the radii cannot be checked (empty: they can)
    bool draws_known = false;
    std::uint64_t seed = 0, attempts = 0;
    bool gravity = true;
    double rolling_angle = 0.0;
    /// Sets these in `options` (options.radii then points into this object).
    void apply(ValidationOptions& options) const;
};
/// From summary.json's text; an empty text (no summary): nothing known.
SummaryChecks summary_checks(std::string_view summary_json);

/// Throws InputError when the packing's dimension is neither 2 nor 3.
ValidationReport validate(const Packing& packing, const ContactGraph& matrix,
                          const ValidationOptions& options);

}  // namespace pourpack
