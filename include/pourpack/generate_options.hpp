// The options of one generated packing as the command line spells them
// (texts such as "512" or "3:7"), and their one checked conversion into
// library objects. `pourpack generate` / `ensemble` and the Python module both
// go through it, so a bad value gets the same one-line message naming the
// option (--width, --radius, ...) wherever it comes from.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/deposition.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/packing_writer.hpp"

namespace pourpack {

struct TargetChoice;  // calibration.hpp

/// Everything `generate` (and `ensemble`) takes, as text; empty means the
/// default.
struct GenerateOptions {
    std::int64_t dim = 2;  ///< 2: discs, 3: spheres
    std::string width = "512";
    std::string depth;   ///< 3D: empty means the width
    std::string height;  ///< empty: 512, or open when count is given
    bool periodic = false;
    std::string container = "box";  ///< box, or cylinder (3D, with cyl_radius)
    std::string cyl_radius;          ///< --cyl-radius Rc
    DistributionSpec radii;  ///< kept verbatim for summary.json
    std::string seed = "1";
    std::string eps;  ///< empty: 1e-6 * Rmin
    std::int64_t max_failures = 1000;
    std::int64_t count = -1;  ///< -1: not given
    std::string method = "exact";  ///< exact, step or rsa
    std::string target_fraction;   ///< --method rsa: stop at this packing fraction; empty: none
    std::string dy;     ///< empty: 0.01 * Rmin
    std::string neck;   ///< empty: hard discs
    std::string rolling_angle;  ///< degrees; empty: 0 (no rolling friction)
    /// The interior packing fraction wanted (calibration.hpp): the rolling
    /// angle comes from a calibration; empty: none.
    std::string target_eta;
    std::string calibration;  ///< a calibration file of `pourpack calibrate`; empty: the shipped ones
    std::string trace;  ///< disc ids (1-based, comma-separated) whose paths go to trace.csv
    std::string zone_text = "4";
    std::string format = "csv";  ///< csv, npy or both (packing_writer.hpp)
    bool dense = false;     ///< connectivity.txt whatever the size
    bool no_dense = false;  ///< never connectivity.txt
    /// Keep every particle in memory even where the run could stream (the
    /// files are the same; for comparison and for tests).
    bool no_stream = false;
    /// Particles a streaming run holds before it forgets any (empty: 2^20).
    std::string stream_window;
};

/// Checked deposition options (InputError naming the option and the value).
/// Also checks format and the dense flags, so that nothing is written before
/// every option is known to be good.
/// for_generate: options of `pourpack generate`, which streams when it can
/// (generate_streams): they then carry an evictable stand-in, checked for
/// the memory of a window (check_options), to be replaced by the stream's.
/// With a target_eta, the rolling angle is the calibration's
/// (calibration.hpp), and `target`, when given, gets the whole choice.
DepositionOptions make_deposition_options(const GenerateOptions& options, bool for_generate = false,
                                          TargetChoice* target = nullptr);
/// Whether `generate` with these options streams (PackingStream::Eviction):
/// nothing it writes needs the whole packing at once (the csv / npy files
/// only, no dense matrix, no --no-stream), the pour is the exact method's,
/// and the smallest contact radius is at least 1e-3 of Rmax.
bool generate_streams(const GenerateOptions& options, const DepositionOptions& deposition);
/// The contact gap: eps, or 1e-6 * Rmin.
double contact_eps(const GenerateOptions& options, const RadiusDistribution& radii);
/// The streaming window (--stream-window, >= 16384; default 2^20).
std::size_t stream_window(const GenerateOptions& options);
/// The boundary zone in units of Rmax (zone_text, default 4).
double boundary_zone(const GenerateOptions& options);

/// The files of a packing folder these options ask for: the formats of
/// `format`, and connectivity.txt by dense / no_dense, else while the
/// matrix's nodes (particles and walls) are few (dense_by_default).
PackingFiles packing_files(const GenerateOptions& options, std::size_t nodes);

/// The options of an ensemble of `runs` packings (>= 1) on `threads` threads
/// (1..1024), each made with `options`; InputError naming --runs / --threads.
EnsembleOptions make_ensemble_options(const GenerateOptions& options, std::int64_t runs, std::int64_t threads);

/// A whole number 0..2^64-1, or InputError naming the option and the text.
std::uint64_t parse_unsigned(std::string_view text, std::string_view option);
/// --threads checked to be 1..1024 (InputError naming the value).
unsigned checked_threads(std::int64_t threads);
/// A comma-separated list of disc ids, 1-based as in particles.csv
/// (InputError naming the bad entry).
std::vector<std::uint64_t> parse_disc_ids(std::string_view text, std::string_view option);

}  // namespace pourpack
