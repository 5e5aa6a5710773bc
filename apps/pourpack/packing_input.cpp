#include "packing_input.hpp"

#include <cmath>

#include "options.hpp"
#include "pourpack/error.hpp"

namespace pourpack::cli {

void add_packing_input_options(CLI::App& cmd, PackingInputArgs& a) {
    cmd.add_option("--width", a.width, "box width, for a packing without summary.json (replaces a file's)");
    cmd.add_option("--height", a.height, "box height, for a packing without summary.json (default: the file's, else open top)");
    cmd.add_option("--depth", a.depth, "box depth (y) of spheres, for a packing without summary.json");
    cmd.add_option("--dim", a.dim, "2 or 3: the dimension of a particle file (default: 2 when z is absent or constant)");
    cmd.add_option("--frame", a.frame, "the frame of a multi-frame .xyz or LAMMPS dump, 1 = the first (default 1)");
    cmd.add_option("--eps", a.eps, "contact gap of contacts found from the geometry (default: summary.json's, else 1e-6 * Rmin)");
}

FolderLoadOptions load_options(const PackingInputArgs& a) {
    FolderLoadOptions o;
    if (!a.width.empty()) o.width = parse_number(a.width, "--width");
    if (!a.height.empty()) o.height = parse_number(a.height, "--height");
    if (!a.depth.empty()) o.depth = parse_number(a.depth, "--depth");
    if (!a.eps.empty()) {
        o.eps = parse_number(a.eps, "--eps");
        if (!(*o.eps >= 0.0)) throw InputError("--eps must be >= 0, got " + a.eps);
    }
    if (!a.dim.empty()) {
        if (a.dim != "2" && a.dim != "3") throw InputError("--dim must be 2 or 3, got '" + a.dim + "'");
        o.dimension = a.dim == "2" ? 2 : 3;
    }
    if (!a.frame.empty()) {
        o.frame = parse_unsigned(a.frame, "--frame");
        if (o.frame == 0) throw InputError("--frame: '" + a.frame + "' is not a frame number (the first is 1)");
    }
    if ((o.height || o.depth) && !o.width)
        throw InputError(std::string(o.height ? "--height" : "--depth") + " without --width: give the whole box");
    return o;
}

namespace {

std::string g(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

std::string defects_line(const std::string& path, const LoadedFolder& in, const DefectReport& d) {
    const Container& box = in.packing.box;
    const std::string size = g(box.width) + (box.dimension == 3 ? " x " + g(box.depth) : std::string()) + " x " +
                             (box.has_lid() ? g(box.height) : std::string("open top"));
    std::string s = d.any() ? "warning: " : "";
    s += path + " (a packing from elsewhere, " + in.format + ", " + std::to_string(in.packing.size()) +
         (box.dimension == 3 ? " spheres" : " discs") + " in " + size + (box.periodic ? " periodic" : "") +
         ", box from " + in.box_source + "): " + describe(d, in.ids);
    if (d.overlapping_pairs > 0) s += "; overlapping pairs count as contacts";
    return s;
}

LoadedInput load_input(const std::string& path, const PackingInputArgs& args, std::FILE* report, bool quiet) {
    LoadedInput in{load_packing(path, load_options(args)), std::nullopt};
    if (in.loaded.foreign) {
        DefectOptions options;
        options.neck = in.loaded.neck;
        in.defects = find_defects(in.loaded.packing, options);
        if (report != nullptr && (!quiet || in.defects->any())) {
            std::fprintf(report, "%s\n", defects_line(path, in.loaded, *in.defects).c_str());
            std::fflush(report);
        }
    }
    return in;
}

}  // namespace pourpack::cli
