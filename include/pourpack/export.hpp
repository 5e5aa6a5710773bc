// Exchange formats (SPEC section 10): a packing written for other programs,
// in 2D and 3D alike (the dimension is the container's):
//   MATLAB / Octave .mat (v5, through matio)   write_mat
//   extended XYZ for OVITO                     write_xyz
//   LAMMPS data file, atom_style sphere        write_lammps_data
//   VTK XML PolyData .vtp for ParaView         write_vtp
// Every writer writes to a hidden temporary name beside `path` and renames it
// into place (nothing is left at `path` when it fails), numbers round-trip
// exactly (binary doubles, or the shortest decimal that reads back bitwise
// equal), and failures throw InputError("cannot write '<path>': <reason>").
// docs/formats.md describes every variable and column.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "pourpack/contacts.hpp"
#include "pourpack/container.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::io {

/// What the formats record about how a packing was made, besides its box:
/// whatever is known (a packing from elsewhere may give none of it).
struct ExportMetadata {
    double eps = 0.0;   ///< the contact gap of the contact graph
    double neck = 0.0;  ///< the set overlap (0: hard particles)
    std::optional<std::uint64_t> seed;
    std::string distribution;  ///< the size distribution as text ("R = 7", ...), empty if unknown
    std::optional<double> rmin, rmax;  ///< the distribution's range
};

/// The metadata a folder's summary.json gives (eps, neck, seed, the size
/// distribution's description and range); a folder without one gives only
/// the loader's eps and neck.
ExportMetadata export_metadata(const LoadedFolder& folder);
/// The same from a parsed summary.json alone (its eps and neck), as
/// `generate --format mat,...` writes the formats beside it.
ExportMetadata export_metadata(const FolderSummary& summary);

/// The exchange formats, and their names on the command line.
enum class ExportFormat { Mat, Xyz, Lammps, Vtp };

/// "mat", "xyz", "lammps", "vtp" -> the format; InputError naming the text
/// otherwise.
ExportFormat parse_export_format(std::string_view name);
/// The format's name ("mat", ...) and its file name in a folder
/// ("packing.mat", "packing.xyz", "packing.data", "packing.vtp").
const char* export_format_name(ExportFormat format) noexcept;
const char* export_file_name(ExportFormat format) noexcept;

/// MATLAB v5 .mat: P (n x 4: id x y r; 3D n x 5: id x y z r), C (sparse
/// double, (n+w) x (n+w), symmetric, the w walls last: the contacts.mtx
/// graph), walls (w x 1 cell of wall names in node order), wall_nodes (w x 1,
/// their 1-based node numbers), params (struct: n, dimension, width, height
/// (Inf for an open top), depth (3D), periodic, eps, neck, and when known
/// seed (uint64), rmin, rmax, distribution).
void write_mat(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box,
               const ExportMetadata& metadata);

/// Extended XYZ (OVITO, ASE): the count, a comment line of key=value pairs
/// `Lattice="..." Origin="..." Properties=id:I:1:pos:R:3:radius:R:1
/// pbc="T F F" dimension=2`, one line `id x y z r` per particle. 2D discs lie
/// at z = 0 in a cell of thickness 2 Rmax centred on z = 0. An open top is
/// closed at the highest particle's top.
void write_xyz(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box,
               const ExportMetadata& metadata);

/// LAMMPS data file for `atom_style sphere`: one atom type, the box bounds
/// (2D: z from -Rmax to Rmax, use `dimension 2`), and `Atoms # sphere` lines
/// `id 1 diameter density x y z` (density 1; 2D z = 0). An open top is
/// closed at the highest particle's top.
void write_lammps_data(const std::string& path, const Packing& packing, const ContactGraph& graph,
                       const Container& box, const ExportMetadata& metadata);

/// VTK XML PolyData (.vtp, base64 appended binary): the centres as points
/// (z = 0 in 2D), point data id (Int64), radius (Float64), coordination
/// (Int32: disc-disc contacts) and walls (UInt8 bit mask, bit k = the wall at
/// node offset k), one vertex cell per particle and one line per
/// particle-particle contact (wall contacts are the `walls` bits).
void write_vtp(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box,
               const ExportMetadata& metadata);

/// Writes `format` with the writer above.
void write_export(ExportFormat format, const std::string& path, const Packing& packing, const ContactGraph& graph,
                  const Container& box, const ExportMetadata& metadata);

}  // namespace pourpack::io
