// Random sequential addition (rsa.hpp). One code path for discs and spheres:
// everything is a template on the dimension D.
//
// The placed particles live in a uniform cell grid of side >= 2 Rmax, each
// cell a linked list through one int32 per particle (flat arrays, grown by
// doubling, none per particle): every particle that can overlap a candidate
// is in its cell or one of the 3^D - 1 around it (wrapped along a periodic
// axis), so an attempt costs O(1). The candidate's own cell is scanned first:
// near jamming almost every attempt is a rejection, and the nearest
// particles reject it soonest.

#include "deposition/rsa.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "pourpack/error.hpp"
#include "pourpack/random.hpp"
#include "io/number_text.hpp"

namespace pourpack::detail {

namespace {

/// The placed particles of one run and their cell grid.
template <int D>
class RsaGrid {
public:
    /// `bound`: at most this many particles can be placed; the grid has at
    /// most 4 * bound + 64 cells (wider cells when the box is much larger
    /// than the particles: they change nothing but speed).
    RsaGrid(const Container& box, double rmax, double bound) {
        double n[D];
        auto cells_at = [&](double side) {
            double total = 1.0;
            for (int a = 0; a < D; ++a) {
                n[a] = std::max(1.0, std::floor(box.extent(a) / side));
                total *= n[a];
            }
            return total;
        };
        // The margin keeps |dx| < r_i + r_j <= 2 Rmax strictly below one cell
        // after the rounding of the cell index.
        double side = 2.0 * rmax * (1.0 + 1e-9);
        const double cap = 4.0 * bound + 64.0;
        double total = cells_at(side);
        if (total > cap) {
            double measure = 1.0;
            for (int a = 0; a < D; ++a) measure *= box.extent(a);
            side = std::max(side, std::pow(measure / cap, 1.0 / D));
            while ((total = cells_at(side)) > cap) side *= 1.25;
        }
        std::size_t stride = 1;
        for (int a = 0; a < D; ++a) {
            extent_[a] = box.extent(a);
            half_[a] = 0.5 * extent_[a];
            wraps_[a] = box.wraps(a);
            cells_[a] = static_cast<std::int64_t>(n[a]);
            inverse_[a] = n[a] / extent_[a];
            stride_[a] = static_cast<std::int64_t>(stride);
            stride *= static_cast<std::size_t>(cells_[a]);
        }
        head_.assign(stride, -1);
    }

    void reserve(std::size_t n) {
        particles_.reserve(n);
        next_.reserve(n);
    }

    /// Whether a particle of radius r at c overlaps a placed one (closer than
    /// the sum of the radii; touching is allowed).
    bool overlaps(const double* c, double r) const noexcept {
        std::int64_t k[D];
        for (int a = 0; a < D; ++a) k[a] = cell_index(a, c[a]);
        // Offsets 0, -1, +1 along each axis: the own cell first.
        constexpr int kOffsets[3] = {0, -1, 1};
        constexpr int kCells = D == 3 ? 27 : 9;
        for (int o = 0; o < kCells; ++o) {
            std::int64_t cell = 0;
            bool inside = true;
            int rest = o;
            for (int a = 0; a < D; ++a) {
                std::int64_t q = k[a] + kOffsets[rest % 3];
                rest /= 3;
                if (q < 0 || q >= cells_[a]) {
                    if (!wraps_[a]) {
                        inside = false;
                        break;
                    }
                    q = q < 0 ? q + cells_[a] : q - cells_[a];
                }
                cell += q * stride_[a];
            }
            if (!inside) continue;
            for (std::int32_t j = head_[static_cast<std::size_t>(cell)]; j >= 0;
                 j = next_[static_cast<std::size_t>(j)]) {
                const std::array<double, D + 1>& p = particles_[static_cast<std::size_t>(j)];
                double d2 = 0.0;
                for (int a = 0; a < D; ++a) {
                    double d = c[a] - p[static_cast<std::size_t>(a)];
                    if (wraps_[a]) {
                        // |d| < L: the minimum image is one shift at most.
                        if (d > half_[a]) d -= extent_[a];
                        else if (d < -half_[a]) d += extent_[a];
                    }
                    d2 += d * d;
                }
                const double s = r + p[D];
                if (d2 < s * s) return true;
            }
        }
        return false;
    }

    void insert(const double* c, double r) {
        std::int64_t cell = 0;
        for (int a = 0; a < D; ++a) cell += cell_index(a, c[a]) * stride_[a];
        std::array<double, D + 1> p;
        for (int a = 0; a < D; ++a) p[static_cast<std::size_t>(a)] = c[a];
        p[D] = r;
        const auto id = static_cast<std::int32_t>(particles_.size());
        particles_.push_back(p);
        next_.push_back(head_[static_cast<std::size_t>(cell)]);
        head_[static_cast<std::size_t>(cell)] = id;
    }

private:
    std::int64_t cell_index(int a, double c) const noexcept {
        // c >= 0 and c * inverse <= cells (centres lie in the box), so the
        // conversion cannot overflow; the clamp takes rounding at the ends.
        const double u = std::clamp(c * inverse_[a], 0.0, static_cast<double>(cells_[a] - 1));
        return static_cast<std::int64_t>(u);
    }

    double extent_[D];
    double half_[D];
    double inverse_[D];
    bool wraps_[D];
    std::int64_t cells_[D];
    std::int64_t stride_[D];
    std::vector<std::int32_t> head_;
    std::vector<std::int32_t> next_;
    std::vector<std::array<double, D + 1>> particles_;
};

template <int D>
void run_rsa_dimension(const DepositionOptions& o, Packing& packing, DepositionStats& stats) {
    const Container& box = o.box;
    const double rmin = o.radii.rmin(), rmax = o.radii.rmax();
    double measure = 1.0;
    for (int a = 0; a < D; ++a) measure *= box.extent(a);
    // How many particles can be placed: the densest packing of the smallest
    // ones, the count, the target (each particle adds at least the measure of
    // the smallest).
    const double smallest = D == 3 ? 4.0 / 3.0 * std::numbers::pi * rmin * rmin * rmin : std::numbers::pi * rmin * rmin;
    double bound = (D == 3 ? 0.7405 : 0.9069) * measure / smallest;
    if (o.count) bound = std::min(bound, static_cast<double>(o.count));
    if (o.target_fraction > 0.0) bound = std::min(bound, o.target_fraction * measure / smallest + 1.0);

    RsaGrid<D> grid(box, rmax, bound);
    if (o.count) {
        packing.reserve(o.count);
        grid.reserve(o.count);
    }
    // The packing fraction after each particle, computed as
    // Packing::packing_fraction() computes it (the same sum in the same
    // order, the same expression), so that the target is met exactly when
    // the packing's own fraction meets it.
    double sum = 0.0;
    auto fraction = [&]() {
        if constexpr (D == 3) return 4.0 / 3.0 * std::numbers::pi * sum / (box.width * box.depth * box.height);
        else return std::numbers::pi * sum / (box.width * box.height);
    };
    std::uint64_t consecutive = 0;
    for (std::uint64_t k = 0;; ++k) {
        if (o.count && packing.size() >= o.count) break;
        if (o.progress && (k & 0xFFFFF) == 0 && k > 0) o.progress(packing.size(), stats.attempts);
        SplitMix64 g(derive_seed(o.seed, k));
        const double r = o.radii.sample(g.uniform());
        double c[D];
        for (int a = 0; a < D; ++a) {
            const double e = box.extent(a);
            const double u = g.uniform();
            if (box.wraps(a)) {
                c[a] = e * u;
                if (c[a] >= e) c[a] -= e;  // e * u rounded up to e
            } else {
                c[a] = r + (e - 2.0 * r) * u;
            }
        }
        ++stats.attempts;
        if (grid.overlaps(c, r)) {
            ++stats.discards;
            if (++consecutive >= o.max_failures) {
                stats.last_rejections = consecutive;
                break;
            }
            continue;
        }
        stats.last_rejections = consecutive;
        consecutive = 0;
        grid.insert(c, r);
        if constexpr (D == 3) {
            packing.push_back(c[0], c[1], c[2], r);
            sum += r * r * r;
        } else {
            packing.push_back(c[0], c[1], r);
            sum += r * r;
        }
        if (o.target_fraction > 0.0 && fraction() >= o.target_fraction) break;
    }
    if (o.progress) o.progress(packing.size(), stats.attempts);
}

}  // namespace

void check_rsa_options(const DepositionOptions& o) {
    const bool spheres = o.box.dimension == 3;
    if (!o.box.has_lid())
        throw InputError(std::string("--method rsa fills a closed box: give its height (--height H); with --count "
                                     "and no --height the top is open and has no ") +
                         (spheres ? "volume" : "area"));
    if (std::isnan(o.target_fraction) || o.target_fraction < 0.0 || o.target_fraction >= 1.0)
        throw InputError("target fraction must be > 0 and < 1, got " + shortest_text(o.target_fraction));
    if (o.neck > 0.0)
        throw InputError("a neck (set overlap) needs the exact method, got neck " + shortest_text(o.neck) + " with rsa");
    if (!o.trace.empty())
        throw InputError(std::string("rsa places ") + (spheres ? "spheres" : "discs") +
                         " without paths: nothing to trace, got trace of " + (spheres ? "sphere " : "disc ") +
                         std::to_string(o.trace.front() + 1) + " with --method rsa");
}

void run_rsa(const DepositionOptions& o, Packing& packing, DepositionStats& stats) {
    if (o.box.dimension == 3) run_rsa_dimension<3>(o, packing, stats);
    else run_rsa_dimension<2>(o, packing, stats);
}

}  // namespace pourpack::detail
