#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <filesystem>

#include "commands.hpp"
#include "options.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/validate.hpp"
#include "pourpack/validate_streamed.hpp"
#include "pourpack/voronoi.hpp"

namespace pourpack::cli {

void add_validate_options(CLI::App& cmd, ValidateArgs& a) {
    cmd.add_option("dir", a.dir,
                   "output folder of `pourpack generate`, or a packing from elsewhere (a folder without "
                   "summary.json, or a particle file: .csv, .npy, .xyz, LAMMPS .dump)")
        ->required();
    add_packing_input_options(cmd, a.input);
    cmd.add_flag("--quiet", a.quiet, "print only failures");
    cmd.add_flag("--stream", a.stream,
                 "read the files in chunks, in bounded memory (the default for a generate folder of more than "
                 "2 million particles); needs the contact file's entries sorted, as generate writes them");
    cmd.add_flag("--no-stream", a.no_stream, "load the whole packing into memory, whatever its size")->excludes("--stream");
}

namespace {

/// Above this many particles a generate folder is validated streaming.
constexpr std::uint64_t kStreamAbove = 2'000'000;

/// Prints the report; returns the exit status.
int print_report(const ValidateArgs& a, const ValidationReport& report, const std::string& radii_not_checked,
                 std::uint64_t particles, int dimension, std::uint64_t contacts, bool foreign) {
    for (const auto& check : report.checks) {
        if (!check.not_checked.empty()) {
            if (!a.quiet)
                std::printf("--    %s: %s (%s)\n", check.name.c_str(),
                            check.not_applicable ? "not applicable" : "not checked", check.not_checked.c_str());
            continue;
        }
        if (check.failures == 0) {
            if (!a.quiet) std::printf("ok    %s\n", check.name.c_str());
            continue;
        }
        std::printf("FAIL  %s: %zu failures\n", check.name.c_str(), check.failures);
        for (const auto& ex : check.examples) std::printf("      %s\n", ex.c_str());
    }
    if (!radii_not_checked.empty() && !a.quiet) std::printf("--    radii: not checked (%s)\n", radii_not_checked.c_str());
    const bool ok = report.ok();
    if (!a.quiet || !ok)
        std::printf("%s: %llu %s, %llu contacts: %s%s\n", a.dir.c_str(), static_cast<unsigned long long>(particles),
                    dimension == 3 ? "spheres" : "discs", static_cast<unsigned long long>(contacts),
                    ok ? "valid" : "INVALID", foreign && ok ? " (the checks that apply to a packing from elsewhere)" : "");
    return ok ? 0 : 1;
}

}  // namespace

int run_validate(const ValidateArgs& a) {
    // A folder of generate, without a tessellation to check (that needs the
    // packing in memory) and without the options of a packing from elsewhere.
    const PackingInputArgs& in_args = a.input;
    std::error_code ec;
    const bool plain = in_args.width.empty() && in_args.height.empty() && in_args.depth.empty() &&
                       in_args.dim.empty() && in_args.frame.empty() && in_args.eps.empty() &&
                       !std::filesystem::exists(std::filesystem::path(a.dir) / "voronoi.csv", ec);
    const std::optional<std::uint64_t> count = plain ? generate_folder_count(a.dir) : std::nullopt;
    if (a.stream && !count)
        throw InputError("validate --stream: '" + a.dir +
                         "' is not a folder of `pourpack generate` (summary.json, a particle and a contact file, "
                         "no voronoi.csv), or options for a packing from elsewhere were given");
    if (count && (a.stream || (*count > kStreamAbove && !a.no_stream))) {
        const StreamedValidation v = validate_streamed(a.dir);
        return print_report(a, v.report, v.radii_not_checked, v.particles, v.dimension, v.contacts, false);
    }
    const LoadedInput in = load_input(a.dir, a.input, stdout);
    const LoadedFolder& loaded = in.loaded;
    if (!loaded.contacts_from_file && !loaded.foreign)
        throw InputError("validate: '" + a.dir + "' has neither contacts.mtx nor contacts.npy");
    const Packing& packing = loaded.packing;
    const ContactGraph& matrix = loaded.graph;

    ValidationOptions options;
    options.eps = loaded.eps;
    options.neck = loaded.neck;
    // A packing from elsewhere has no placement order (stability is not
    // checked) and perhaps no contact file (nor is the matrix then).
    options.placement_order = !loaded.foreign;
    options.matrix_from_file = loaded.contacts_from_file;
    // The size distribution, the draws and gravity, as the summary says.
    const SummaryChecks from_summary = summary_checks(loaded.summary.present ? loaded.summary.json : std::string());
    from_summary.apply(options);
    const std::string& radii_not_checked = from_summary.radii_not_checked;

    ValidationReport report = validate(packing, matrix, options);
    // The tessellation of `pourpack voronoi`, when the folder holds one: its
    // own checker of the files (voronoi.hpp), not the tessellation re-run.
    const std::filesystem::path voronoi_csv = std::filesystem::path(a.dir) / "voronoi.csv";
    if (std::filesystem::is_directory(a.dir) && std::filesystem::exists(voronoi_csv)) {
        const VoronoiCheck v = check_voronoi_files(voronoi_csv.string(), (std::filesystem::path(a.dir) / "cells.csv").string(),
                                                   packing, matrix, loaded.ids);
        ValidationReport::Check check;
        check.name = "voronoi";
        check.failures = v.failures;
        check.examples = v.examples;
        report.checks.push_back(check);
    }
    return print_report(a, report, radii_not_checked, packing.size(), packing.dimension(), matrix.edges().size(),
                        loaded.foreign);
}

}  // namespace pourpack::cli
