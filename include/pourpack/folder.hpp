// A packing folder (SPEC section 3) read back: the one loader every command
// uses. It takes the particles from particles.csv or particles.npy, the box
// and parameters from summary.json (or from the caller, for a packing made
// elsewhere), and the contacts from contacts.mtx / contacts.npy or, when the
// folder has none, from the geometry with the contact gap eps and the neck.
// Everything read is checked: a box whose sides or volume are not finite and
// positive, a non-finite coordinate, a radius that is not positive, a particle
// wholly outside the box, a contact file that does not fit the particles are
// all InputError (exit status 2 on the command line), naming the value.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/container.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

/// What a folder's summary.json says that readers need. The whole document
/// stays in `json` (text) for commands that want more (validate reads the
/// size distribution from it).
struct FolderSummary {
    bool present = false;  ///< the folder had a summary.json
    Container box;
    double eps = 0.0;   ///< the contact gap of contacts.mtx
    double neck = 0.0;  ///< the set overlap (0: hard particles)
    double rolling_angle = 0.0;  ///< the pour's rolling friction, degrees (0: none)
    double zone = 4.0;  ///< the boundary zone of the interior statistics, in Rmax
    double rmin = 0.0, rmax = 0.0;  ///< the size distribution's range (0: not given)
    bool has_n = false;             ///< the summary gives the particle count n
    std::uint64_t n = 0;
    std::string json;   ///< the file's text
};

/// Parses the text of a summary.json (`name` is used in messages). Checks the
/// box (width, height or null for an open top, depth and dimension when 3D),
/// eps >= 0 and 0 <= neck: finite and in range. Throws InputError naming the
/// file and the value.
FolderSummary parse_summary(std::string_view text, const std::string& name);

/// Throws InputError unless the box's sides are finite and positive (an open
/// top, height = inf, is allowed when `open_top_allowed`) and its area
/// (volume) is finite; `where` starts the message.
void check_box(const Container& box, const std::string& where, bool open_top_allowed = true);

struct FolderLoadOptions {
    /// Override or supply the box (a packing from elsewhere has no summary).
    std::optional<double> width, height, depth;
    /// Contact gap and neck for contacts found from the geometry; default:
    /// the summary's, else eps = 1e-6 * Rmin and no neck.
    std::optional<double> eps, neck;
    /// Find the contacts from the geometry even when the folder has a file.
    bool contacts_from_geometry = false;
    /// A particle file's dimension (2 or 3; default: from the file) and the
    /// frame read from it (1 = the first), for load_packing.
    std::optional<int> dimension;
    std::uint64_t frame = 1;
};

struct LoadedFolder {
    Packing packing;
    ContactGraph graph;
    bool contacts_from_file = false;  ///< graph read from contacts.mtx/.npy
    FolderSummary summary;            ///< summary.present false without one
    double eps = 0.0;                 ///< the contact gap the graph stands for
    double neck = 0.0;
    std::string particles_file;  ///< the file the particles came from
    std::string contacts_file;   ///< the contact file, empty if from geometry
    /// A packing from elsewhere: a folder without summary.json, or a bare
    /// particle file. Its order is not a placement order.
    bool foreign = false;
    std::string format = "CSV";  ///< the particle file's format (io::format_name)
    std::string box_source;      ///< "summary.json", "--width/--height", "Lattice", "BOX BOUNDS", ...
    /// The particle file's ids, in the packing's order; empty: 1..n.
    std::vector<std::uint64_t> ids;
};

/// Reads folder `dir`. A folder without summary.json is an incomplete run
/// (generate writes the summary last) unless the caller gives the box
/// (options.width): then it is taken as a packing from elsewhere. Throws
/// InputError (naming the file and the value) on anything missing, malformed
/// or inconsistent.
LoadedFolder load_folder(const std::string& dir, const FolderLoadOptions& options = {});

/// The one entry point of every reading command: a folder (load_folder), or
/// a bare particle file of any format that io::particle_file_format knows
/// (.csv, .npy, extended .xyz, LAMMPS .dump; foreign.hpp). A file's box
/// comes from the options (each side given replaces the file's), else from
/// the file (Lattice and Origin, BOX BOUNDS; shifted to start at 0, particles
/// wrapped into a periodic box), else InputError asking for --width and
/// --height; its contacts are found from the geometry. The particles are
/// checked as load_folder checks them.
LoadedFolder load_packing(const std::string& path, const FolderLoadOptions& options = {});

}  // namespace pourpack
