// Extended XYZ (the OVITO / ASE convention): line 1 the particle count, line
// 2 key=value pairs (the cell as Lattice, its Origin, the columns as
// Properties, the periodic axes as pbc), then one line per particle.

#include <string>

#include "io/atomic_file.hpp"
#include "io/export_common.hpp"
#include "pourpack/export.hpp"

namespace pourpack::io {

using detail::put_shortest;
using detail::shortest;

void write_xyz(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box,
               const ExportMetadata& /*metadata*/) {
    detail::check_export(path, packing, graph, box);
    const bool three = box.dimension == 3;
    const double height = detail::closed_height(packing, box);
    // 2D discs lie at z = 0 in a slab [-t, t]; 3D boxes are [0,L]x[0,W]x[0,H].
    const double t = detail::slab_half_thickness(packing);
    const double a = box.width, b = three ? box.depth : height, c = three ? height : 2.0 * t;
    const std::string zero = "0";

    detail::AtomicFile out(path);
    out.put_uint(packing.size());
    out.put('\n');
    std::string header = "Lattice=\"" + shortest(a) + " 0 0 0 " + shortest(b) + " 0 0 0 " + shortest(c) + "\"";
    header += " Origin=\"0 0 " + (three ? zero : shortest(-t)) + "\"";
    header += " Properties=id:I:1:pos:R:3:radius:R:1";
    header += std::string(" pbc=\"") + (box.wraps(0) ? "T" : "F") + " " + (three && box.wraps(1) ? "T" : "F") + " F\"";
    header += " dimension=" + std::to_string(box.dimension);
    // A cylinder: the Lattice is its bounding box; the container itself as keys.
    if (three && box.cylinder) header += " container=cylinder cyl_radius=" + shortest(box.cyl_radius);
    header += "\n";
    out.append(header);
    for (std::size_t i = 0; i < packing.size(); ++i) {
        out.put_uint(i + 1);
        out.put(' ');
        put_centre(out, packing, i);
        out.put(' ');
        put_shortest(out, packing.r[i]);
        out.put('\n');
    }
    out.commit();
}

}  // namespace pourpack::io
