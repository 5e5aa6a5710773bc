// `ensemble --keep` (and the Python module's ensemble(keep=...)): every run
// of an ensemble writes its packing folder, FOLDER/run-0001, run-0002, ...,
// as `pourpack generate` writes it (summary.json last).
#pragma once

#include <string>

#include "pourpack/ensemble.hpp"
#include "pourpack/generate_options.hpp"

namespace pourpack {

/// The folder name of run `run` (0-based): "run-0001", ...
std::string run_folder_name(std::size_t run);

/// Sets options.on_run so that each run writes `folder`/run_folder_name(run)
/// with the files `generate` asks for; `folder` must exist (an OutputFolder)
/// while the ensemble runs. options must be make_ensemble_options(generate, ...).
void keep_run_folders(EnsembleOptions& options, const GenerateOptions& generate, const std::string& folder);

}  // namespace pourpack
