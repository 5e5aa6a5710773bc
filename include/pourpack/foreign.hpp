// Packings made elsewhere (docs/foreign-packings.md): the particles of one
// frame of an extended XYZ file (OVITO, ASE) or of a LAMMPS dump, with the box
// the file gives, if any. Every reading command takes these files through the
// one loader (folder.hpp load_packing); these are its readers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pourpack/container.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::io {

/// The formats a packing can be read from.
enum class ParticleFileFormat { Csv, Npy, ExtXyz, LammpsDump };

/// The format of a particle file: by extension (.csv, .npy, .xyz / .extxyz,
/// .dump / .lammpstrj), else by its first bytes (a LAMMPS dump starts with
/// `ITEM:`, an XYZ file with its particle count, a .npy file with its magic,
/// a CSV with `id,`). InputError naming the file when it is none of them.
ParticleFileFormat particle_file_format(const std::string& path);
/// "CSV", "npy", "extended XYZ", "LAMMPS dump".
const char* format_name(ParticleFileFormat format);

struct ForeignReadOptions {
    /// 2 or 3; unset: from the file (no z column, or every z equal: 2D).
    std::optional<int> dimension;
    /// The frame to read, 1 = the first.
    std::uint64_t frame = 1;
};

/// One frame of a particle file.
struct ForeignParticles {
    /// Particles in the order of their ids (file order without an id column);
    /// packing.box.dimension is set, the rest of the box is `box` when the
    /// file gives one. Coordinates are shifted so that the file's box starts
    /// at 0 (pourpack's boxes do), and unchanged when it gives none.
    Packing packing;
    /// The file's ids in that order; empty when it has no id column.
    std::vector<std::uint64_t> ids;
    /// The box of the file (Lattice and Origin, or BOX BOUNDS), if given.
    std::optional<Container> box;
    /// Where the box came from ("Lattice", "BOX BOUNDS"), empty without one.
    std::string box_source;
    /// Why the file's box cannot be pourpack's (periodic along gravity, or
    /// along some side axes only): then `box` is empty and the box must come
    /// from the options.
    std::string box_problem;
    /// The frames the file holds before and including the one read.
    std::uint64_t frame = 1;
};

/// Extended XYZ (the first line a particle count, the second key=value pairs
/// with `Properties=name:type:count:...` naming the columns, in any order: a
/// position `pos` (R:3, or R:2 for discs), a radius `radius` (or `diameter`),
/// optional `id` (I:1); other columns are skipped), `Lattice="ax ay az bx by
/// bz cx cy cz"` (orthogonal only), `Origin="ox oy oz"`, `pbc="T T F"`. A
/// plain XYZ (no Properties) reads `species x y z radius`. InputError naming
/// the file, the line and the bad value on anything malformed.
ForeignParticles read_extxyz(const std::string& path, const ForeignReadOptions& options = {});

/// LAMMPS dump (`ITEM: TIMESTEP`, `ITEM: NUMBER OF ATOMS`, `ITEM: BOX BOUNDS
/// pp ff ...` (orthogonal only), `ITEM: ATOMS id type x y z radius`): columns
/// in any order, `x`/`xs` (scaled)/`xu` (unwrapped) per axis, `radius` or
/// `diameter`; other items and columns are skipped. InputError naming the
/// file, the line and the bad value on anything malformed, a triclinic box
/// included.
ForeignParticles read_lammps_dump(const std::string& path, const ForeignReadOptions& options = {});

}  // namespace pourpack::io
