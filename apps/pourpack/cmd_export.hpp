// `pourpack export DIR --to mat|xyz|lammps|vtp [--out FILE]`: a packing folder
// written in an exchange format (pourpack/export.hpp, docs/formats.md).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace pourpack::cli {

struct ExportArgs {
    std::string dir;
    std::string to;   // mat, xyz, lammps or vtp
    std::string out;  // empty: DIR/packing.mat|.xyz|.data|.vtp
    bool quiet = false;
};
void add_export_options(CLI::App& cmd, ExportArgs& args);
int run_export(const ExportArgs& args);

}  // namespace pourpack::cli
