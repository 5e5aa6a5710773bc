// The path of a dropped particle (exact method): its falls and rolls, segment
// by segment, as recorded by the deposition when asked (DepositionOptions::trace,
// `pourpack generate --trace`), written to trace.csv and drawn by
// `pourpack render --trace`. One structure for discs (2D) and spheres (3D).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace pourpack {

/// One segment of a particle centre's path.
///
/// 2D (discs): the centre moves in the (x, y) plane, y up; a roll turns
/// around one pivot disc.
///
/// 3D (spheres): the centre moves in (x, y, z), z up; x0, y0, x1, y1 are the
/// horizontal coordinates and z0, z1 the heights. A roll follows the arc the
/// sphere engine computes, c(s) = C + radius (cos s e1 + sin s e2) for s in
/// [0, angle] (C = (cx, cy, cz); e1, e2 orthonormal, e1 from C to the start,
/// e2 the direction of motion at the start): on one support (pivot; support2
/// = -1) the meridian, a great circle of the sphere of radius rho + rho_pivot
/// around it; on two supports (pivot and support2: a sphere id >= 0, or a
/// side wall as wall_partner(w) <= -2, wall.hpp) the circle where the two
/// constraint surfaces meet. The recorded end (x1, y1, z1) is exactly where
/// the engine puts the centre (on the floor: z1 = r), c(angle) up to
/// rounding. In a periodic box a segment is in the frame of its start (the
/// supports' images nearest it), so its end may lie outside [0, L) x [0, W);
/// the next segment starts at the end wrapped back.
struct TraceSegment {
    enum class Kind { Fall, Roll };
    Kind kind = Kind::Fall;
    /// Start and end of the centre. 2D: the first fall starts at y0 =
    /// +infinity (the disc comes from above everything); 3D: at z0 = +infinity.
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
    /// A roll: the particle rolled around (0-based index; 3D: the first
    /// support), 2D the pivot's centre (cx, cy), the arc's radius (sum of the
    /// contact radii; 3D the arc's radius) and the direction, +1 clockwise
    /// (towards +x) or -1 anticlockwise (2D only; 0 in 3D). A fall: pivot -1,
    /// the rest 0.
    std::int64_t pivot = -1;
    double cx = 0.0, cy = 0.0, radius = 0.0;
    int dir = 0;
    // 3D only (0, -1 and false in 2D and for falls).
    double z0 = 0.0, z1 = 0.0;       ///< heights of the start and the end
    double cz = 0.0;                 ///< height of the arc's centre C
    std::array<double, 3> e1{};      ///< unit vector from C to the start
    std::array<double, 3> e2{};      ///< unit tangent at the start, e1 . e2 = 0
    double angle = 0.0;              ///< the angle swept, in [0, pi)
    std::int64_t support2 = -1;      ///< second support of a circle roll, or -1
    bool balance = false;            ///< the roll leaves an exact balance (a drawn direction)
};

/// The path of particle `disc` (0-based placement index): its segments in
/// order; the last one ends where the particle rests. `dimension`: 2 for a
/// disc, 3 for a sphere (which fields of TraceSegment count).
struct DiscTrace {
    std::uint64_t disc = 0;
    std::vector<TraceSegment> segments;
    int dimension = 2;
};

}  // namespace pourpack
