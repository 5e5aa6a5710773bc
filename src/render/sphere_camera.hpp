// The perspective camera of the 3D picture and its layout: where the camera
// stands, how a point projects to pixels, and the size of the picture that
// holds the projected box and spheres (spheres.hpp).
#pragma once

#include "geometry/vec3.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/image.hpp"

namespace pourpack::render::detail {

using pourpack::detail::Vec3;

struct SphereCamera {
    Vec3 eye{0.0, 0.0, 0.0};
    Vec3 right{1.0, 0.0, 0.0}, up{0.0, 0.0, 1.0}, forward{0.0, 1.0, 0.0};  ///< orthonormal, forward into the view
    double focal = 1.0;           ///< pixels per unit of tangent
    double ox = 0.0, oy = 0.0;    ///< pixel of the optical axis

    /// Distance in front of the camera (along forward).
    double depth(Vec3 p) const noexcept { return pourpack::detail::dot(p - eye, forward); }
    /// The pixel of p (y down); p must be in front (depth > 0).
    void project(Vec3 p, double& px, double& py) const noexcept {
        const Vec3 v = p - eye;
        const double d = pourpack::detail::dot(v, forward);
        px = ox + focal * pourpack::detail::dot(v, right) / d;
        py = oy - focal * pourpack::detail::dot(v, up) / d;
    }
};

struct PerspectiveLayout {
    SphereCamera camera;
    double box_height = 0.0;  ///< the lid, or the highest sphere top (open box)
    double ui = 1.0;          ///< scale of margins, lines and text (ImageLayout::ui)
    double margin = 16.0;
    int legend_height = 0;
    int width = 0, height = 0;
};

/// Camera and picture size for `packing` (InputError on a bad elevation,
/// scale or width, or a picture too big).
PerspectiveLayout perspective_layout(const Packing& packing, const RenderOptions& options, double elevation_deg,
                                     bool legend);

}  // namespace pourpack::render::detail
