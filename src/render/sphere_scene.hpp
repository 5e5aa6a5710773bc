// The two pictures of a 3D packing (spheres.hpp), each from the packing, the
// colours of its spheres and the options.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "disc_style.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/spheres.hpp"

namespace pourpack::render::detail {

/// The perspective view from above at an angle; with options.contacts the
/// network over the spheres faded (graph: over the packing's spheres), and
/// options.traces (3D paths) over everything.
std::string render_perspective(const Packing& packing, const ContactGraph* graph, const DiscStyle& style,
                               const RenderOptions& options, const SphereView& view, ImageFormat format);

/// A slice: the circles cut by the plane view.slice_axis = view.slice_at as
/// a 2D packing in the plane's coordinates (across, up), the sphere each
/// comes from, and the layout of its picture (image.hpp). InputError when the
/// plane is outside the box.
struct SliceScene {
    Packing plane;
    std::vector<std::size_t> sphere;
    ImageLayout layout;
    bool legend = false;
};
SliceScene slice_scene(const Packing& packing, const RenderOptions& options, const SphereView& view);

/// The circles cut by the plane view.slice_axis = view.slice_at; with
/// options.contacts the contacts between cut spheres and from cut spheres to
/// the walls across the plane, and options.traces projected onto the plane.
std::string render_slice(const Packing& packing, const ContactGraph* graph, const DiscStyle& style,
                         const RenderOptions& options, const SphereView& view, ImageFormat format);

}  // namespace pourpack::render::detail
