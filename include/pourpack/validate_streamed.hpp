// validate (validate.hpp) of a folder of `pourpack generate` too long to hold
// in memory: the particle and contact files are read a buffer at a time, in
// id order, twice, and only a window of the particles near the one being
// checked is kept (src/analysis/validate_streamed.cpp says why that window
// loses nothing). The report is validate()'s on the loaded folder, check for
// check, count for count, example for example; a malformed folder is the
// loader's InputError (folder.hpp), with one more: the contact file's
// entries must be sorted by (row, column), as generate writes them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "pourpack/validate.hpp"

namespace pourpack {

struct StreamedValidationOptions {
    /// Particles per block: the window is trimmed at each block's start,
    /// against the lowest particle of that block and all later ones.
    std::size_t block = 65536;
    /// The Kolmogorov-Smirnov test of the radii sorts at most this many at
    /// once; a larger sample is sorted a slice of values at a time (exact:
    /// the same statistic, one more pass over the sample per slice).
    std::size_t ks_memory = 20'000'000;
};

struct StreamedValidation {
    ValidationReport report;
    int dimension = 2;
    std::uint64_t particles = 0;
    std::uint64_t contacts = 0;       ///< distinct entries of the contact file
    std::string radii_not_checked;    ///< as SummaryChecks::radii_not_checked
    std::size_t peak_window = 0;      ///< the most particles kept at once
};

/// The particle count of a folder of `pourpack generate` (summary.json with
/// "n", a particle file and a contact file), or nothing if it is not one.
std::optional<std::uint64_t> generate_folder_count(const std::string& dir);

/// Validates folder `dir` streaming. Throws InputError as load_folder would.
StreamedValidation validate_streamed(const std::string& dir, const StreamedValidationOptions& options = {});

}  // namespace pourpack
