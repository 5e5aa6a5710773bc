// LAMMPS data file for `atom_style sphere` (read_data): a header with the
// counts and the box bounds, then `Atoms # sphere` lines
// `atom-ID atom-type diameter density x y z`.

#include <string>

#include "io/atomic_file.hpp"
#include "io/export_common.hpp"
#include "pourpack/export.hpp"
#include "pourpack/version.hpp"

namespace pourpack::io {

using detail::put_shortest;
using detail::shortest;

void write_lammps_data(const std::string& path, const Packing& packing, const ContactGraph& graph,
                       const Container& box, const ExportMetadata& metadata) {
    detail::check_export(path, packing, graph, box);
    const bool three = box.dimension == 3;
    const double height = detail::closed_height(packing, box);
    // 2D: the discs at z = 0 in a thin slab that straddles z = 0, as LAMMPS's
    // `dimension 2` wants.
    const double t = detail::slab_half_thickness(packing);
    const double yhi = three ? box.depth : height;

    std::string head = "LAMMPS data file (atom_style sphere) written by pourpack ";
    head += version;
    head += three ? ": spheres, 3D" : ": discs, 2D (use dimension 2)";
    // LAMMPS knows no cylindrical box: the header says so, the box is its bounding box.
    if (three && box.cylinder)
        head += ", container cylinder of radius " + shortest(box.cyl_radius) + " about the vertical axis x = y = " +
                shortest(box.cyl_radius) + " (the box below is its bounding box)";
    else
        head += box.periodic ? (three ? ", periodic in x and y" : ", periodic in x") : ", walls on every side";
    if (!box.has_lid()) head += ", open top closed at the highest particle";
    head += ", eps " + shortest(metadata.eps) + "\n\n";
    head += std::to_string(packing.size()) + " atoms\n1 atom types\n\n";
    head += "0 " + shortest(box.width) + " xlo xhi\n";
    head += "0 " + shortest(yhi) + " ylo yhi\n";
    head += (three ? "0 " + shortest(height) : shortest(-t) + " " + shortest(t)) + " zlo zhi\n";
    head += "\nAtoms # sphere\n\n";

    detail::AtomicFile out(path);
    out.append(head);
    for (std::size_t i = 0; i < packing.size(); ++i) {
        out.put_uint(i + 1);
        out.append(" 1 ");
        put_shortest(out, 2.0 * packing.r[i]);  // doubling is exact: LAMMPS halves it back
        out.append(" 1 ");
        put_centre(out, packing, i);
        out.put('\n');
    }
    out.commit();
}

}  // namespace pourpack::io
