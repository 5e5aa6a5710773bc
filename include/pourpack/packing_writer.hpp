// Writing a packing folder (SPEC section 3) as `pourpack generate` does: the
// particle and contact files of each format asked for, connectivity.txt,
// trace.csv, and summary.json last (its completion mark, output_folder.hpp).
// The command line and the Python module's Packing.save() both call it, so
// their folders are the same byte for byte (but the timings).
//
// Formats are a list of names looked up in one table (packing_writer.cpp):
// each writes its files into the folder and names them. New formats (MATLAB
// .mat, extended XYZ, LAMMPS data, VTK .vtp: SPEC section 10) are new rows.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/output_folder.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/packing_figures.hpp"
#include "pourpack/packing_stream.hpp"
#include "pourpack/trace.hpp"

namespace pourpack {

/// How a packing was made: what its summary.json records.
struct PackingRun {
    DepositionOptions options;      ///< box, radii, seed, ... (progress unused)
    DistributionSpec distribution;  ///< the size-distribution options as given, so validate can rebuild them
    DepositionStats stats;
    std::vector<std::uint64_t> traced;  ///< 0-based placement indices of the traced discs that were placed
    double eps = 0.0;   ///< the contact gap of the graph
    double zone = 4.0;  ///< boundary zone of the interior statistics, in Rmax
};

/// The run of a finished deposition (its options, stats and traces).
PackingRun packing_run(const Deposition& deposition, const DistributionSpec& distribution, double eps, double zone);

/// The JSON text of the size-distribution options as summary.json keeps them
/// ("radius" is "7" when no option was given).
std::string distribution_json(const DistributionSpec& spec);
/// The inverse: the size-distribution options from that JSON object's text
/// (fields that are missing or not strings stay empty). InputError when the
/// text is not a JSON object.
DistributionSpec distribution_spec_from_json(std::string_view object_json);

/// summary.json of a packing (a JSON object, text), without "files" and
/// "timings": every parameter, the version, n, attempts, discards, the
/// packing fraction, contact and coordination counts. `dense`: whether the
/// folder holds connectivity.txt.
std::string packing_summary(const Packing& packing, const ContactGraph& graph, const PackingRun& run, bool dense);
/// The same from the packing's figures (packing_figures.hpp: of a whole
/// packing, or accumulated while it streamed).
std::string packing_summary(const PackingFigures& figures, const PackingRun& run, bool dense);

/// The names of the formats write_packing_folder() knows, in table order.
std::vector<std::string> packing_formats();
/// The formats of the --format option: "csv", "npy" or "both" (= csv, npy),
/// with exchange formats added ("csv,mat"), or "none" alone (no formats:
/// summary.json only); InputError naming the text otherwise.
std::vector<std::string> format_list(std::string_view format_option);

/// Whether connectivity.txt (n + walls squared numbers) is written when
/// neither --dense nor --no-dense is given: while the nodes, n + walls, are
/// at most 10000.
bool dense_by_default(std::size_t nodes);
bool dense_by_default(const ContactGraph& graph);

struct PackingFiles {
    std::vector<std::string> formats{"csv"};  ///< names of packing_formats(), written in this order
    bool dense = false;                       ///< connectivity.txt
    const std::vector<DiscTrace>* traces = nullptr;  ///< trace.csv, when set
    /// The formats whose files this stream has written (its finish() done):
    /// only their names are listed.
    const PackingStream* streamed = nullptr;
};

/// Writes the folder's files: each format's, connectivity.txt when dense and
/// trace.csv when traces are given; then summary.json from `summary` (a JSON
/// object, e.g. packing_summary()) with "files" set to the names written and,
/// when it has a "timings" object, the seconds of these writes added to its
/// "write_s" (0 when absent; a stream's time when set). Returns the
/// summary.json text written. InputError (nothing kept: the folder's
/// clean-up removes what was written) on an unknown format or a failed write.
std::string write_packing_folder(OutputFolder& folder, const Packing& packing, const ContactGraph& graph,
                                 std::string_view summary, const PackingFiles& files);

}  // namespace pourpack
