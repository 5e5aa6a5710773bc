// The picture of a packing on a canvas: background, walls, discs, contacts,
// legend. Shared by single pictures and the frames of the filling process.
#pragma once

#include "canvas.hpp"
#include "disc_style.hpp"

namespace pourpack::render::detail {

/// Draws `shown` (all of its discs; `graph` over them) into the layout of the
/// full picture. The legend band is drawn only when `legend`.
void draw_scene(Canvas& canvas, const Packing& shown, const ContactGraph& graph, const DiscStyle& style,
                const ImageLayout& layout, bool contacts, bool legend);

/// InputError unless `graph` covers the packing's discs when they are needed.
void check_graph(const Packing& packing, const ContactGraph& graph, const RenderOptions& options);

}  // namespace pourpack::render::detail
