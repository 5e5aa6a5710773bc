// LAMMPS dump files (`dump custom` / `dump atom`), read from the format's
// definition:
//
//   ITEM: TIMESTEP
//   0
//   ITEM: NUMBER OF ATOMS
//   N
//   ITEM: BOX BOUNDS pp pp ff          orthogonal only (a triclinic box adds
//   xlo xhi                            "xy xz yz" and a third number a line)
//   ylo yhi
//   zlo zhi
//   ITEM: ATOMS id type x y z radius   N lines, the columns as named
//
// repeated once per frame. Columns may come in any order: x, xs (scaled by
// the box), xu or xsu (unwrapped) per axis; radius, or diameter; id when
// there. Other ITEMs (UNITS, TIME, ...) and columns are skipped.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/foreign_particles.hpp"
#include "pourpack/error.hpp"
#include "pourpack/foreign.hpp"

namespace pourpack::io {

using detail::bad_line;
using detail::quote;

namespace {

using detail::kMaxColumns;
using detail::kMaxParticles;

std::string_view trim_blanks(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

/// "ITEM: NAME ..." -> "NAME ..."; false for any other line.
bool item_of(std::string_view line, std::string_view& item) {
    line = trim_blanks(line);
    if (line.substr(0, 5) != "ITEM:") return false;
    item = trim_blanks(line.substr(5));
    return true;
}

bool starts(std::string_view s, std::string_view head) { return s.substr(0, head.size()) == head; }

/// What one column of an ATOMS line is: the id, a coordinate (axis, scaled),
/// the radius or diameter, or nothing pourpack needs.
struct Column {
    enum Kind { Skip, Id, Coordinate, Radius, Diameter } kind = Skip;
    int axis = 0;
    bool scaled = false;
};

}  // namespace

ForeignParticles read_lammps_dump(const std::string& path, const ForeignReadOptions& options) {
    if (options.frame == 0) throw InputError(path + ": frame 0 asked for; frames count from 1");
    detail::LineReader reader(path);
    std::string_view line, item;
    std::uint64_t frame = 0;   // ATOMS sections seen
    bool have_count = false;   // NUMBER OF ATOMS of the current frame read
    std::uint64_t n = 0;
    std::optional<detail::FileBox> box;
    bool in_unknown_item = false;
    bool any = false;
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        if (k == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        if (!item_of(line, item)) {
            if (trim_blanks(line).empty() || in_unknown_item) continue;
            bad_line(path, k, any ? "expected an 'ITEM:' line, found " + quote(line)
                                  : "not a LAMMPS dump: expected 'ITEM: TIMESTEP', found " + quote(line));
        }
        any = true;
        in_unknown_item = false;
        if (item == "TIMESTEP") {
            if (!reader.next(line)) bad_line(path, k + 1, "the timestep is missing");
            std::string_view w[2];
            if (detail::split_words(line, w, 1) != 1)
                bad_line(path, k + 1, "expected the timestep, found " + quote(line));
            have_count = false;
            box.reset();
        } else if (item == "NUMBER OF ATOMS") {
            if (!reader.next(line)) bad_line(path, k + 1, "the number of atoms is missing");
            std::string_view w[2];
            if (detail::split_words(line, w, 1) != 1)
                bad_line(path, k + 1, "expected the number of atoms, found " + quote(line));
            n = detail::count_number(w[0], path, k + 1, "the number of atoms", kMaxParticles);
            have_count = true;
        } else if (starts(item, "BOX BOUNDS")) {
            std::string_view flags[8];
            const std::size_t nf = detail::split_words(item.substr(10), flags, 7);
            for (std::size_t f = 0; f < nf && f < 7; ++f)
                if (flags[f] == "xy" || flags[f] == "xz" || flags[f] == "yz")
                    bad_line(path, k, "a triclinic box (" + quote(item) +
                                          "): pourpack's boxes are rectangular; give the box with --width and --height");
            if (nf > 3) bad_line(path, k, "BOX BOUNDS: expected at most 3 boundary flags, found " + quote(item.substr(10)));
            detail::FileBox b;
            b.line = k;
            b.source = "BOX BOUNDS";
            for (std::size_t f = 0; f < nf; ++f) {
                const std::string_view fl = flags[f];
                if (fl.size() != 2 || std::string_view("pfsm").find(fl[0]) == std::string_view::npos ||
                    std::string_view("pfsm").find(fl[1]) == std::string_view::npos || ((fl[0] == 'p') != (fl[1] == 'p')))
                    bad_line(path, k, "BOX BOUNDS: the boundary flag " + quote(fl) + " is not pp, ff, fs, sm, ...");
                b.periodic[f] = fl == "pp";
            }
            static constexpr const char* names[3] = {"x", "y", "z"};
            for (std::size_t a = 0; a < 3; ++a) {
                if (!reader.next(line)) bad_line(path, k + a + 1, std::string("BOX BOUNDS: the ") + names[a] + " bounds are missing");
                const std::size_t kb = reader.line_number();
                std::string_view w[4];
                const std::size_t got = detail::split_words(line, w, 3);
                if (got == 3)
                    bad_line(path, kb, "BOX BOUNDS: three numbers " + quote(line) +
                                           " (a triclinic box): pourpack's boxes are rectangular");
                if (got != 2)
                    bad_line(path, kb, std::string("BOX BOUNDS: expected the ") + names[a] + " bounds lo hi, found " + quote(line));
                b.lo[a] = detail::finite_number(w[0], path, kb, std::string(names[a]) + "lo");
                b.hi[a] = detail::finite_number(w[1], path, kb, std::string(names[a]) + "hi");
                if (!(b.hi[a] > b.lo[a]))
                    bad_line(path, kb, std::string("BOX BOUNDS: ") + names[a] + "hi " + quote(w[1]) + " is not above " +
                                           names[a] + "lo " + quote(w[0]));
                if (!std::isfinite(b.hi[a] - b.lo[a]))
                    bad_line(path, kb, std::string("BOX BOUNDS: the ") + names[a] + " extent overflows");
            }
            box = b;
        } else if (starts(item, "ATOMS")) {
            if (!have_count) bad_line(path, k, "ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
            ++frame;
            have_count = false;
            if (frame < options.frame) {
                for (std::uint64_t i = 0; i < n; ++i)
                    if (!reader.next(line))
                        bad_line(path, reader.line_number() + 1,
                                 "frame " + std::to_string(frame) + " ends after " + std::to_string(i) +
                                     " atoms, its count says " + std::to_string(n));
                continue;
            }
            // The columns (copied: the line's bytes are the reader's until
            // its next line).
            const std::string header(trim_blanks(item.substr(5)));
            std::vector<std::string_view> names(kMaxColumns + 1);
            const std::size_t width = detail::split_words(header, names.data(), kMaxColumns);
            if (width > kMaxColumns) bad_line(path, k, "more than " + std::to_string(kMaxColumns) + " columns");
            std::vector<Column> cols(width);
            int axis_column[3] = {-1, -1, -1};
            int radius_column = -1, id_column = -1;
            for (std::size_t c = 0; c < width; ++c) {
                const std::string_view nm = names[c];
                Column& col = cols[c];
                for (int a = 0; a < 3; ++a) {
                    const std::string base(1, "xyz"[a]);
                    if (nm == base || nm == base + "u" || nm == base + "s" || nm == base + "su") {
                        if (axis_column[a] >= 0)
                            bad_line(path, k, "ITEM: ATOMS has two " + base + " columns (" + quote(nm) + ")");
                        axis_column[a] = static_cast<int>(c);
                        col = {Column::Coordinate, a, nm.size() >= 2 && nm[1] == 's'};
                    }
                }
                if (nm == "radius" || nm == "diameter") {
                    if (radius_column >= 0) bad_line(path, k, "ITEM: ATOMS has both radius and diameter (or one twice)");
                    radius_column = static_cast<int>(c);
                    col.kind = nm == "radius" ? Column::Radius : Column::Diameter;
                } else if (nm == "id") {
                    if (id_column >= 0) bad_line(path, k, "ITEM: ATOMS has two id columns");
                    id_column = static_cast<int>(c);
                    col.kind = Column::Id;
                }
            }
            if (axis_column[0] < 0 || axis_column[1] < 0)
                bad_line(path, k, "ITEM: ATOMS " + quote(header) + " lacks the x or y column");
            if (radius_column < 0)
                bad_line(path, k, "ITEM: ATOMS " + quote(header) + " has no radius (or diameter) column");
            for (int a = 0; a < 3; ++a)
                if (axis_column[a] >= 0 && cols[static_cast<std::size_t>(axis_column[a])].scaled && !box)
                    bad_line(path, k, std::string("scaled coordinates (") + "xyz"[a] + "s) need ITEM: BOX BOUNDS before the atoms");
            const bool diameter = cols[static_cast<std::size_t>(radius_column)].kind == Column::Diameter;

            detail::ParticleColumns pc;
            pc.has_ids = id_column >= 0;
            pc.has_z = axis_column[2] >= 0;
            pc.reserve(n, reader.file_size());
            std::vector<std::string_view> fields(width + 1);
            for (std::uint64_t i = 0; i < n; ++i) {
                if (!reader.next(line))
                    bad_line(path, reader.line_number() + 1,
                             "the file ends after " + std::to_string(i) + " atoms, the count says " + std::to_string(n));
                const std::size_t ka = reader.line_number();
                const std::size_t got = detail::split_words(line, fields.data(), width);
                if (got != width)
                    bad_line(path, ka, "expected " + std::to_string(width) + " columns (" + detail::printable(header) +
                                           "), found " + (got > width ? "more" : std::to_string(got)));
                double radius = 0.0;
                for (std::size_t c = 0; c < width; ++c) {
                    const Column& col = cols[c];
                    switch (col.kind) {
                        case Column::Skip: break;
                        case Column::Id: pc.ids.push_back(detail::id_number(fields[c], path, ka)); break;
                        case Column::Coordinate: {
                            const auto a = static_cast<std::size_t>(col.axis);
                            double v = detail::finite_number(fields[c], path, ka, std::string(names[c]));
                            if (col.scaled) {
                                v = box->lo[a] + v * (box->hi[a] - box->lo[a]);
                                if (!std::isfinite(v))
                                    bad_line(path, ka, std::string(names[c]) + " " + quote(fields[c]) +
                                                           " scaled by the box is not finite");
                            }
                            pc.c[a].push_back(v);
                            break;
                        }
                        case Column::Radius: radius = detail::finite_number(fields[c], path, ka, "radius"); break;
                        case Column::Diameter: radius = 0.5 * detail::finite_number(fields[c], path, ka, "diameter"); break;
                    }
                }
                if (!(radius > 0.0))
                    bad_line(path, ka, std::string(diameter ? "diameter " : "radius ") +
                                           quote(fields[static_cast<std::size_t>(radius_column)]) + " is not positive");
                pc.r.push_back(radius);
            }
            ForeignParticles out = detail::finish_particles(std::move(pc), box, options, path);
            out.frame = frame;
            return out;
        } else {
            in_unknown_item = true;  // UNITS, TIME, ...: its lines are skipped
        }
    }
    if (!any) bad_line(path, 1, "empty file, expected 'ITEM: TIMESTEP'");
    if (frame == 0) throw InputError(path + ": no ITEM: ATOMS section");
    throw InputError(path + " holds " + std::to_string(frame) + " frame" + (frame == 1 ? "" : "s") + ", frame " +
                     std::to_string(options.frame) + " asked for");
}

}  // namespace pourpack::io
