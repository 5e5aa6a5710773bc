// The pictures of 3D packings (spheres.hpp): checks, colours, the choice of
// view, and the file.
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/spheres.hpp"
#include "sphere_camera.hpp"
#include "sphere_scene.hpp"
#include "sphere_style.hpp"

namespace pourpack::render {

void parse_sphere_coloring(std::string_view name, RenderOptions& options, SphereView& view) {
    if (name == "height") {
        view.by_height = true;
        return;
    }
    try {
        options.coloring = parse_coloring(name);
        view.by_height = false;
    } catch (const InputError&) {
        throw InputError("--color: '" + std::string(name) +
                         "' is not one of none|radius|coordination|order|cluster|psi6|height");
    }
}

namespace {

void check_packing(const Packing& packing, const ContactGraph* graph, const RenderOptions& options) {
    if (packing.dimension() != 3)
        throw InputError("render: the packing is " + std::to_string(packing.dimension()) +
                         "D; the sphere pictures need a 3D packing");
    if (packing.z.size() != packing.size())
        throw InputError("render: the packing has " + std::to_string(packing.size()) + " radii but " +
                         std::to_string(packing.z.size()) + " heights");
    if (options.contacts && graph == nullptr) throw InputError("render: --contacts needs the contacts");
    if (options.contacts && (graph->discs() != packing.size() || graph->dimension() != 3))
        throw InputError("render: the contact graph has " + std::to_string(graph->discs()) + " " +
                         (graph->dimension() == 3 ? "spheres" : "discs") + ", the packing " +
                         std::to_string(packing.size()) + " spheres (is contacts.mtx from another packing?)");
    for (const DiscTrace& t : options.traces) {
        if (t.dimension != 3)
            throw InputError("render: --trace: the path of particle " + std::to_string(t.disc + 1) +
                             " is of a disc (2D trace.csv); the packing holds spheres");
        if (t.disc >= packing.size())
            throw InputError("render: --trace: sphere " + std::to_string(t.disc + 1) + " is past the last sphere " +
                             std::to_string(packing.size()));
    }
}

}  // namespace

PictureSize sphere_picture_size(const Packing& packing, const RenderOptions& options, const SphereView& view) {
    RenderOptions checked = options;
    checked.contacts = false;  // the graph is checked when drawing
    check_packing(packing, nullptr, checked);
    if (view.kind == SphereView::Kind::Slice) {
        const ImageLayout l = detail::slice_scene(packing, options, view).layout;
        return {l.width, l.height};
    }
    const detail::PerspectiveLayout l =
        detail::perspective_layout(packing, options, view.elevation, detail::sphere_legend(options, view.by_height));
    return {l.width, l.height};
}

std::string render_spheres(const Packing& packing, const ContactGraph* graph, const RenderOptions& options,
                           const SphereView& view, ImageFormat format) {
    check_packing(packing, graph, options);
    const detail::DiscStyle style = detail::style_spheres(packing, graph, options, view.by_height);
    if (view.kind == SphereView::Kind::Slice)
        return detail::render_slice(packing, graph, style, options, view, format);
    return detail::render_perspective(packing, graph, style, options, view, format);
}

void write_spheres(const Packing& packing, const ContactGraph* graph, const RenderOptions& options,
                   const SphereView& view, const std::string& path) {
    const ImageFormat format = image_format(path);
    io::write_text_file(path, render_spheres(packing, graph, options, view, format));
}

}  // namespace pourpack::render
