#include "cmd_render.hpp"
#include "commands.hpp"  // run_voronoi_render, run_voronoi_plot

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "options.hpp"
#include "output_folder.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/frames.hpp"
#include "pourpack/render/image.hpp"
#include "pourpack/render/spheres.hpp"

namespace fs = std::filesystem;

namespace pourpack::cli {

void add_render_options(CLI::App& cmd, RenderArgs& a) {
    cmd.add_option("dir", a.dir,
                   "a packing folder (particles.csv or .npy, contacts.mtx or .npy, summary.json), or a particle file "
                   "(.csv, .npy, .xyz, LAMMPS .dump)")
        ->required();
    add_packing_input_options(cmd, a.input);
    cmd.add_option("--out", a.out, "picture FILE.png|.svg|.pdf; with --frames, a folder")->required();
    cmd.add_option("--color", a.color, "none|radius|coordination|order|cluster|psi6 (bond order: |psi6| of discs, q6 of spheres), 3D "
                   "also height (default none)");
    cmd.add_option("--slice", a.slice,
                   "3D: the circles a plane cuts, AXIS=VALUE (z=20: horizontal; x=... or y=...: vertical) "
                   "(default: a perspective view from above at an angle)");
    cmd.add_flag("--contacts", a.contacts, "draw the contact network (centre to centre, and to the walls)");
    cmd.add_option("--scale", a.scale, "pixels per length unit (default: the box's longer side at 1024 px)");
    cmd.add_option("--width-px", a.width_px, "picture width in pixels (the height follows the box)");
    cmd.add_option("--frames", a.frames, "K PNG snapshots of the filling process, plus contact_sheet.png");
    cmd.add_option("--trace", a.trace,
                   "draw the recorded paths of discs I,J,... or 'all' (trace.csv of generate --trace)");
    cmd.add_flag("--no-legend", a.no_legend, "no legend or colour bar");
    cmd.add_flag("--voronoi", a.voronoi,
                 "the Laguerre cells over the particles, --color fraction|neighbours (spheres: of --slice, default z = "
                 "half the height)");
    cmd.add_flag("--quiet", a.quiet, "print nothing on success");
}

int run_render(const RenderArgs& a) {
    if (a.voronoi) return run_voronoi_render(a);  // cmd_voronoi.cpp
    const auto start = std::chrono::steady_clock::now();
    render::RenderOptions options;
    // "height" (3D only) is told apart once the packing is read.
    if (a.color != "height") options.coloring = render::parse_coloring(a.color);
    options.contacts = a.contacts;
    options.legend = !a.no_legend;
    if (!a.scale.empty()) {
        options.scale = parse_number(a.scale, "--scale");
        if (!(options.scale > 0.0)) throw InputError("--scale: '" + a.scale + "' is not a positive number");
    }
    if (!a.width_px.empty()) {
        const std::uint64_t w = parse_unsigned(a.width_px, "--width-px");
        if (w < 64 || w > 32767) throw InputError("--width-px: '" + a.width_px + "' is not in 64..32767");
        options.width_px = static_cast<int>(w);
    }
    int frames = 0;
    if (!a.frames.empty()) {
        const std::uint64_t k = parse_unsigned(a.frames, "--frames");
        if (k < 1 || k > 999) throw InputError("--frames: '" + a.frames + "' is not in 1..999");
        frames = static_cast<int>(k);
        if (fs::exists(a.out) && !fs::is_directory(a.out))
            throw InputError("--out: '" + a.out + "' is a file; --frames writes a folder");
    } else {
        render::image_format(a.out);  // a bad extension fails before any reading
    }

    if (!a.trace.empty() && frames > 0) throw InputError("--trace: draws on a single picture, not with --frames");

    // The contacts from contacts.mtx / contacts.npy, else from the geometry
    // with the run's gap and neck.
    const LoadedInput input = load_input(a.dir, a.input, stderr, a.quiet);
    const LoadedFolder& in = input.loaded;
    // A packing from elsewhere: its overlapping pairs marked in red.
    if (input.defects) options.overlaps = input.defects->overlapping;
    const bool spheres = in.packing.dimension() == 3;
    render::SphereView view;
    if (spheres) {
        if (frames > 0) throw InputError("--frames: snapshots of the filling are 2D only, '" + a.dir + "' holds spheres");
        if (!a.slice.empty()) view = render::parse_slice(a.slice);
        render::parse_sphere_coloring(a.color, options, view);
    } else {
        if (!a.slice.empty()) throw InputError("--slice " + a.slice + ": slices are of 3D packings, '" + a.dir + "' holds discs");
        if (a.color == "height") throw InputError("--color height: for 3D packings, '" + a.dir + "' holds discs");
    }
    if (!a.trace.empty()) {
        const fs::path file = fs::path(a.dir) / "trace.csv";
        if (!fs::exists(file))
            throw InputError("--trace: no trace.csv in '" + a.dir + "' (record paths with pourpack generate --trace)");
        std::vector<DiscTrace> all = io::read_trace_csv(file.string());
        for (const DiscTrace& t : all)
            if (t.disc >= in.packing.size())
                throw InputError(file.string() + ": disc " + std::to_string(t.disc + 1) + " is past the last disc " +
                                 std::to_string(in.packing.size()));
        if (a.trace == "all") {
            options.traces = std::move(all);
        } else {
            for (const std::uint64_t id : parse_disc_ids(a.trace, "--trace")) {
                const auto it = std::find_if(all.begin(), all.end(), [&](const DiscTrace& t) { return t.disc + 1 == id; });
                if (it == all.end())
                    throw InputError("--trace: disc " + std::to_string(id) + " is not in " + file.string());
                options.traces.push_back(*it);
            }
        }
    }
    if (in.summary.present) {
        // Colour radii on the requested range, not just the one drawn.
        const auto summary = nlohmann::json::parse(in.summary.json);
        const auto par = summary.find("parameters");
        if (par != summary.end() && par->is_object() && par->contains("rmin") && (*par)["rmin"].is_number() &&
            par->contains("rmax") && (*par)["rmax"].is_number()) {
            options.radius_lo = (*par)["rmin"].get<double>();
            options.radius_hi = (*par)["rmax"].get<double>();
        }
    }
    // Checks the size before anything is written.
    int width_px = 0, height_px = 0;
    if (spheres) {
        const render::PictureSize size = render::sphere_picture_size(in.packing, options, view);
        width_px = size.width;
        height_px = size.height;
    } else {
        const render::ImageLayout layout = render::image_layout(in.packing, options);
        width_px = layout.width;
        height_px = layout.height;
    }

    if (frames == 0) {
        const fs::path out(a.out);
        if (out.has_parent_path() && !fs::exists(out.parent_path())) {
            std::error_code ec;
            fs::create_directories(out.parent_path(), ec);
            if (ec) throw InputError("--out: cannot create '" + out.parent_path().string() + "': " + ec.message());
        }
        if (spheres)
            render::write_spheres(in.packing, &in.graph, options, view, a.out);
        else
            render::write_image(in.packing, in.graph, options, a.out);
    } else {
        OutputFolder folder(a.out);
        render::render_frames(
            in.packing, in.graph, options, frames,
            [&](const std::string& name, const std::string& bytes) { io::write_text_file(folder.file(name), bytes); });
        folder.keep();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!a.quiet) {
        if (frames == 0)
            std::printf("%s: %zu %s, %d x %d px, %.2f s\n", a.out.c_str(), in.packing.size(),
                        spheres ? "spheres" : "discs", width_px, height_px, seconds);
        else
            std::printf("%s: %d frames of %d x %d px and contact_sheet.png, %zu discs, %.2f s\n", a.out.c_str(), frames,
                        width_px, height_px, in.packing.size(), seconds);
    }
    return 0;
}

}  // namespace pourpack::cli
