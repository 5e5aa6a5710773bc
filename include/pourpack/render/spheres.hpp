// Pictures of 3D packings (SPEC section 6): a perspective view of the pile
// from above at an angle, or a planar slice through it.
//
// Perspective. The camera stands outside the box, in front of it and a little
// to the left (azimuth 30 degrees from the -y axis), `elevation` degrees above
// the horizontal, looking at the centre of the box (its height: the lid, or
// the highest sphere top for an open box), at 3 box diagonals from it. The
// spheres are drawn far to near (painter's algorithm, one sort), each as the
// projected circle of radius f R / depth at its projected centre, lit from
// the upper left (diffuse and specular shading, a thin dark outline). The box
// is a wireframe: the floor (lightly filled), the vertical edges and the top
// rectangle (the lid, or faintly the rim at the pile's top); the edges nearest
// the camera and the top are drawn over the spheres, translucent. Spheres
// that nearer ones hide entirely are skipped. PNG is painted pixel by pixel (fast for 10^6
// spheres); PDF and SVG use one cairo radial gradient per sphere.
//
// Slice. The plane axis = at (x, y or z) cuts sphere i when |c_i - at| < R_i,
// in a circle of radius sqrt(R_i^2 - d^2). The circles are drawn in the
// plane's coordinates exactly as the 2D picture draws discs (image.hpp: same
// size rule, walls, outline, legend, SVG with one <circle> per cut sphere
// inside <g id="discs">): a z slice shows x across and y up in the L x W
// rectangle; an x slice y across and z up; a y slice x across and z up, with
// the floor below, and the lid when the box has one.
//
// Colours. RenderOptions::coloring as in 2D (radius, coordination from the
// sphere-sphere contacts, order, cluster, none), or by height: the map over
// the centres' heights [min z, max z]. Coordination is centred on 6 in 3D
// (the isostatic number of frictionless spheres), where 2D centres it on 4.
// A colour bar or swatches sit below the picture as in 2D.
//
// Size. Slices follow image.hpp's rule. The perspective picture follows it
// with the projected box and spheres in place of the box: the longer side of
// the drawing is 1024 px by default (plus margins m = 16 u and the legend
// band), options.width_px sets the whole width, options.scale the pixels per
// length unit at the box centre's distance.
//
// Contacts (RenderOptions::contacts; the graph is then required). Segments
// from centre to centre for every touching pair and from the centre to the
// contact point on the wall for every wall contact, red on plain spheres,
// near-black on coloured ones, as in 2D. Perspective: the spheres are faded
// towards the background (60 %) and the whole network drawn over them, far
// to near, nearer segments wider and more opaque. Slice: the contacts
// between two spheres the plane cuts (joining their circles' centres) and
// from a cut sphere to a wall across the plane.
//
// Paths (RenderOptions::traces, 3D paths of trace.csv; InputError for 2D
// paths or a sphere past the last). Perspective: each path as a polyline of
// the centre over a white halo (rolls sampled on their recorded arcs), over
// every sphere, and the traced sphere ringed where it rests, in
// kTraceColour. Slice: the paths projected onto the plane (seen from the
// side on an x or y slice, from above on a z slice).
#pragma once

#include <string>
#include <string_view>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/format.hpp"
#include "pourpack/render/image.hpp"

namespace pourpack::render {

struct SphereView {
    enum class Kind { Perspective, Slice };
    Kind kind = Kind::Perspective;
    int slice_axis = 2;       ///< Slice: 0 (x), 1 (y) or 2 (z)
    double slice_at = 0.0;    ///< Slice: the plane's coordinate along slice_axis
    bool by_height = false;   ///< colour by centre height (overrides options.coloring)
    double elevation = 38.0;  ///< Perspective: the camera's angle above the horizontal, degrees (5..85)
};

/// "z=3.5", "x=10", "y=0.25" (spaces around '=' allowed): a Slice view; else
/// InputError("--slice: 'SPEC' ..."). The value must be a finite number.
SphereView parse_slice(std::string_view spec);

/// --color for spheres: "height" sets view.by_height, anything else goes
/// through parse_coloring into options.coloring; InputError naming the value
/// and the choices none|radius|coordination|order|cluster|psi6|height.
void parse_sphere_coloring(std::string_view name, RenderOptions& options, SphereView& view);

struct PictureSize {
    int width = 0, height = 0;  ///< pixels (PNG), points (PDF), user units (SVG)
};
/// The size render_spheres will give, with the same checks (InputError)
/// but nothing drawn.
PictureSize sphere_picture_size(const Packing& packing, const RenderOptions& options, const SphereView& view);

/// The picture of a 3D packing (packing.dimension() == 3), encoded in
/// `format`. `graph` (contacts over the packing's spheres) is needed for the
/// contacts and the coordination and cluster colourings and may be null
/// otherwise. InputError on a 2D packing, a missing or foreign graph, a
/// slice plane outside the box, a path that is not of one of its spheres,
/// or a picture too big (each side 1..32767 px).
std::string render_spheres(const Packing& packing, const ContactGraph* graph, const RenderOptions& options,
                           const SphereView& view, ImageFormat format);
/// render_spheres to a file (format from the extension), written under a
/// temporary name and renamed, like write_image.
void write_spheres(const Packing& packing, const ContactGraph* graph, const RenderOptions& options,
                   const SphereView& view, const std::string& path);

}  // namespace pourpack::render
