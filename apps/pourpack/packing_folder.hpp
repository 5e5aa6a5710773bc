// A packing folder (SPEC section 3) as the commands write and read it.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "options.hpp"
#include "output_folder.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::cli {

/// summary.json of one generated packing, without "timings".
nlohmann::json make_summary(const GenerateArgs& args, const DepositionOptions& options, const Deposition& deposition,
                            const ContactGraph& graph, double eps, double zone, bool dense);

/// Whether connectivity.txt is written: --dense, --no-dense, else while small.
bool write_dense(const GenerateArgs& args, const ContactGraph& graph);

/// Writes particles.csv and contacts.mtx (format "csv"), particles.npy and
/// contacts.npy ("npy"), or all four ("both"), and connectivity.txt if dense.
/// Returns the names written.
std::vector<std::string> write_packing_files(OutputFolder& folder, const Packing& packing, const ContactGraph& graph,
                                             bool dense, const std::string& format = "csv");

struct LoadedPacking {
    Packing packing;
    ContactGraph graph;
    bool has_matrix = false;  ///< contacts.mtx was there
    nlohmann::json summary;   ///< null when there is no summary.json
};

/// Reads a folder: summary.json (if present) for the box, particles.csv (or
/// particles.npy), and contacts.mtx (or contacts.npy) if present. width/height override or replace the summary's
/// box (a packing from elsewhere); an open top is height = infinity.
LoadedPacking load_packing_folder(const std::string& dir, std::optional<double> width = {},
                                  std::optional<double> height = {});

}  // namespace pourpack::cli
