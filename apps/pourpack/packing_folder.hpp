// A packing folder (docs/model.md) as generate writes it; folders are read back
// by the library loader (pourpack/folder.hpp).
#pragma once

#include <nlohmann/json.hpp>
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

}  // namespace pourpack::cli
