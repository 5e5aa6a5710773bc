// The path of a dropped disc (exact method): its falls and rolls, segment by
// segment, as recorded by the deposition when asked (DepositionOptions::trace,
// `pourpack generate --trace`), written to trace.csv and drawn by
// `pourpack render --trace`.
#pragma once

#include <cstdint>
#include <vector>

namespace pourpack {

/// One segment of a disc centre's path.
struct TraceSegment {
    enum class Kind { Fall, Roll };
    Kind kind = Kind::Fall;
    /// Start and end of the centre. The first fall starts at y0 = +infinity
    /// (the disc comes from above everything).
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
    /// A roll: the disc rolled around (0-based index), the pivot's centre, the
    /// arc's radius (sum of the contact radii) and the direction, +1 clockwise
    /// (towards +x) or -1 anticlockwise. A fall: pivot -1, the rest 0.
    std::int64_t pivot = -1;
    double cx = 0.0, cy = 0.0, radius = 0.0;
    int dir = 0;
};

/// The path of disc `disc` (0-based placement index): its segments in order;
/// the last one ends where the disc rests.
struct DiscTrace {
    std::uint64_t disc = 0;
    std::vector<TraceSegment> segments;
};

}  // namespace pourpack
