// The colour of each sphere and the matching legend: the 2D colourings
// (disc_style.hpp) on the spheres, coordination re-centred for 3D, plus the
// colouring by height.
#pragma once

#include "disc_style.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/image.hpp"

namespace pourpack::render::detail {

/// One colour per sphere of `packing` and the legend. `graph` may be null
/// unless the colouring needs it (InputError then, or when it covers another
/// packing).
DiscStyle style_spheres(const Packing& packing, const ContactGraph* graph, const RenderOptions& options,
                        bool by_height);

/// Whether the picture has a legend band.
inline bool sphere_legend(const RenderOptions& options, bool by_height) noexcept {
    return options.legend && (by_height || options.coloring != Coloring::None);
}

}  // namespace pourpack::render::detail
