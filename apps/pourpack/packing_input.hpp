// The input of every command that reads a packing (validate, analyze, render,
// plot, percolate): a folder or a bare particle file (folder.hpp
// load_packing), with the same options everywhere for a packing from
// elsewhere, and, for such a packing, the plain statement of what is wrong
// with it (defects.hpp) before anything is computed from it.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "pourpack/defects.hpp"
#include "pourpack/folder.hpp"

namespace pourpack::cli {

/// The options, as given (checked by load_input).
struct PackingInputArgs {
    std::string width, height, depth;  // the box of a packing without summary.json
    std::string dim;                   // a particle file's dimension
    std::string frame;                 // a particle file's frame, from 1
    std::string eps;                   // contact gap of contacts found from the geometry
};

/// Registers --width, --height, --depth, --dim, --frame and --eps on `cmd`.
void add_packing_input_options(CLI::App& cmd, PackingInputArgs& args);

/// The loader's options from the texts (InputError naming the bad one).
FolderLoadOptions load_options(const PackingInputArgs& args);

struct LoadedInput {
    LoadedFolder loaded;
    /// For a packing from elsewhere: what find_defects found.
    std::optional<DefectReport> defects;
};

/// Reads `path` (folder or file). For a packing from elsewhere, finds its
/// defects and prints one line on `report` (unless null): a "warning:" line
/// naming the overlapping pairs, coincident centres and particles outside
/// the box, or (unless `quiet`) the line that says there are none.
LoadedInput load_input(const std::string& path, const PackingInputArgs& args, std::FILE* report, bool quiet = false);

/// That line (without the newline).
std::string defects_line(const std::string& path, const LoadedFolder& loaded, const DefectReport& defects);

}  // namespace pourpack::cli
