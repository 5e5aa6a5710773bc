// Compaction by tapping (SPEC section 8): the geometric tap of a poured
// packing, the paper's "shaking". A tap of amplitude A (in units of Rmax)
// lifts every particle by A Rmax (1 + u) and shifts it sideways by A Rmax v
// (and A Rmax w along y in 3D), u, v, w uniform on [-1, 1] from the tap's
// random stream; then re-settles the particles one at a time, in increasing
// order of their start heights (or in their placement order), each by the
// exact fall and roll of the deposition engines among those already
// re-settled, after being raised until free if its start overlaps one of
// them. The lid is lifted: no particle is ever discarded. The result is a
// packing whose placement order is the re-settling order, so every
// invariant of SPEC section 5 holds for it as for a poured one.
//
// Tapping t; t.compute(packing); then t.packing(), t.graph() and t.records().
// One code for discs and spheres: the engine is the only thing that differs.
//
// Each record holds the statistics of the packing after its tap: interior
// packing fraction and mean coordination (as analyze), and the bond order:
// the mean |psi6| of the interior discs in 2D, the mean Steinhardt Q6 of the
// interior spheres in 3D (bond_order.hpp, over the contact bonds; analyze's
// psi6_mean / q6_mean).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

enum class TapOrder {
    Height,     ///< re-settle in increasing start height (equal heights: earlier placement first)
    Placement,  ///< re-settle in the current placement order
};

struct TapOptions {
    /// The amplitude of each tap, in units of Rmax (its size is the number of taps).
    std::vector<double> amplitudes;
    TapOrder order = TapOrder::Height;
    std::uint64_t seed = 1;  ///< the taps' random streams (tap t, particle i: derive_seed(derive_seed(seed, t), i))
    double eps = 0.0;        ///< contact gap of the per-tap statistics
    double neck = 0.0;       ///< set overlap of the packing (0: hard particles)
    double rolling_angle = 0.0;  ///< rolling friction of the re-pours, degrees (the packing's own)
    double zone = 4.0;       ///< boundary zone of the per-tap interior statistics, in Rmax
    /// Called after every tap with its number (1-based), the packing and its
    /// contact graph (gap eps, the neck), the one the tap's statistics used
    /// (e.g. snapshots, progress); may be empty.
    std::function<void(std::uint64_t tap, const Packing& packing, const ContactGraph& graph)> after_tap;
};

/// One line of taps.csv: the packing after tap `tap` (tap 0: the start).
struct TapRecord {
    std::uint64_t tap = 0;
    double amplitude = 0.0;
    double packing_fraction_interior = 0.0;  ///< of the interior window below the top surface
    double coordination_mean = 0.0;          ///< over interior particles
    double height = 0.0;                     ///< the highest particle top
    double moved_mean = 0.0;                 ///< mean displacement of the particles by this tap, in Rmax
    double moved_fraction = 0.0;             ///< fraction of particles that moved (by more than 1e-9 Rmax)
    std::uint64_t raised = 0;                ///< particles whose start overlapped and were raised until free
    /// Mean bond order of the interior particles: |psi6| of discs (2D),
    /// Steinhardt Q6 of spheres (3D), over their contacts; NaN with no
    /// interior particle.
    double bond_order = std::numeric_limits<double>::quiet_NaN();
    std::uint64_t locked = 0;                ///< particles at rest only because no motion was possible
};

/// Throws InputError unless every amplitude is finite and >= 0 and there is
/// at least one tap.
void check_tap_options(const TapOptions& options);

/// Parses an amplitude schedule for `taps` taps: "A" (constant), "A0:A1" (a
/// linear ramp from A0 at the first tap to A1 at the last), or a comma list
/// "A1,A2,..." (one per tap; its length sets the number of taps when `taps` is
/// 0, else must equal it). InputError naming the text otherwise.
std::vector<double> amplitude_schedule(const std::string& text, std::uint64_t taps);

/// The Knight et al. law fitted to a compaction curve (Phys. Rev. E 51, 3957,
/// 1995): rho(t) = rho_f - delta / (1 + B ln(1 + t / tau)), least squares.
struct KnightFit {
    bool ok = false;  ///< false with fewer than 5 points
    double rho_f = 0.0, delta = 0.0, B = 0.0, tau = 0.0;
    double rms = 0.0;  ///< root-mean-square residual
};
/// Fits the law to (t, rho), t the tap numbers (0: the start).
KnightFit fit_knight(const std::vector<double>& t, const std::vector<double>& rho);

/// taps.csv, the compaction curve `pourpack tap` writes beside the tapped
/// packing: the header
/// `tap,amplitude,packing_fraction_interior,coordination_mean,height,moved_mean,moved_fraction,raised,bond_order`
/// (bond_order: mean |psi6| of the interior discs in 2D, mean Q6 of the
/// interior spheres in 3D) and one line per record (tap 0, the start, first), numbers as
/// printf("%.17g") (so they read back bit for bit), tap and raised as whole
/// numbers. TapRecord::locked is not in the file.
std::string taps_csv_text(const std::vector<TapRecord>& records);
/// Writes taps_csv_text(records) through a temporary file and a rename.
void write_taps_csv(const std::string& path, const std::vector<TapRecord>& records);
/// Reads taps.csv back (locked = 0). Strict: the exact header, 9 columns on
/// every line, taps numbered 0, 1, 2, ... in order, an amplitude finite and
/// >= 0, every other column a number (nan allowed: an empty interior; bond_order
/// finite and >= 0 or nan) and
/// raised a whole number, at least the line of tap 0. InputError naming the
/// file and the line otherwise.
std::vector<TapRecord> read_taps_csv(const std::string& path);

class Tapping {
public:
    explicit Tapping(TapOptions options);
    /// Taps `start` (a packing in its placement order: poured, or tapped
    /// before) options.amplitudes.size() times.
    void compute(const Packing& start);
    /// The packing after the last tap, in its re-settling order.
    const Packing& packing() const noexcept { return packing_; }
    /// The contact graph of packing() (gap eps, the neck): built once per
    /// tap, for the statistics, and kept for whoever writes the packing.
    const ContactGraph& graph() const noexcept { return graph_; }
    /// Tap 0 (the start) and one record per tap.
    const std::vector<TapRecord>& records() const noexcept { return records_; }

private:
    TapOptions options_;
    Packing packing_;
    ContactGraph graph_;
    std::vector<TapRecord> records_;
};

}  // namespace pourpack
