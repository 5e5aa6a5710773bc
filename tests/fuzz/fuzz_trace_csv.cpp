// trace.csv (io::read_trace_csv), discs (2D) and spheres (3D). An accepted
// file must give traces that keep the format's rules and write back and read
// back bit for bit.
#include <cmath>
#include <numbers>

#include "fuzz_support.hpp"
#include "pourpack/io.hpp"
#include "pourpack/wall.hpp"

namespace {

using namespace pourpack;

bool finite3(const std::array<double, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

bool side_wall(std::int64_t partner) {
    for (const Wall w : {Wall::Left, Wall::Right, Wall::Front, Wall::Back})
        if (partner == wall_partner(w)) return true;
    return false;
}

void check_2d(const DiscTrace& t) {
    for (std::size_t k = 0; k < t.segments.size(); ++k) {
        const TraceSegment& s = t.segments[k];
        const bool roll = s.kind == TraceSegment::Kind::Roll;
        FUZZ_CHECK(k == 0 ? !roll && std::isinf(s.y0) && s.y0 > 0.0 : std::isfinite(s.y0));
        FUZZ_CHECK(std::isfinite(s.x0) && std::isfinite(s.x1) && std::isfinite(s.y1));
        FUZZ_CHECK(roll ? s.pivot >= 0 && static_cast<std::uint64_t>(s.pivot) < t.disc : s.pivot == -1);
        FUZZ_CHECK(roll ? (s.dir == 1 || s.dir == -1) && s.radius > 0.0 : s.dir == 0);
    }
}

void check_3d(const DiscTrace& t) {
    for (std::size_t k = 0; k < t.segments.size(); ++k) {
        const TraceSegment& s = t.segments[k];
        const bool roll = s.kind == TraceSegment::Kind::Roll;
        FUZZ_CHECK(k == 0 ? !roll && std::isinf(s.z0) && s.z0 > 0.0 : std::isfinite(s.z0));
        FUZZ_CHECK(std::isfinite(s.x0) && std::isfinite(s.y0) && std::isfinite(s.x1) && std::isfinite(s.y1) &&
                   std::isfinite(s.z1));
        FUZZ_CHECK(std::isfinite(s.cx) && std::isfinite(s.cy) && std::isfinite(s.cz) && std::isfinite(s.radius) &&
                   finite3(s.e1) && finite3(s.e2) && std::isfinite(s.angle));
        FUZZ_CHECK(s.dir == 0);
        if (roll) {
            FUZZ_CHECK(s.pivot >= 0 && static_cast<std::uint64_t>(s.pivot) < t.disc);
            FUZZ_CHECK(s.support2 == -1 || side_wall(s.support2) ||
                       (s.support2 >= 0 && static_cast<std::uint64_t>(s.support2) < t.disc && s.support2 != s.pivot));
            FUZZ_CHECK(s.radius > 0.0 && s.angle >= 0.0 && s.angle < std::numbers::pi);
        } else {
            FUZZ_CHECK(s.pivot == -1 && s.support2 == -1 && !s.balance);
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string in = fuzz::scratch("trace.csv");
    static const std::string out = fuzz::scratch("trace-again.csv");
    fuzz::write_file(in, data, size);
    std::vector<DiscTrace> traces;
    if (!fuzz::accepts(in, [&] { traces = io::read_trace_csv(in); })) return 0;
    for (const DiscTrace& t : traces) {
        FUZZ_CHECK(!t.segments.empty());
        FUZZ_CHECK(t.dimension == traces.front().dimension);
        FUZZ_CHECK(t.dimension == 2 || t.dimension == 3);
        if (t.dimension == 3) check_3d(t);
        else check_2d(t);
    }
    io::write_trace_csv(out, traces);
    const std::vector<DiscTrace> back = io::read_trace_csv(out);
    FUZZ_CHECK(back.size() == traces.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        FUZZ_CHECK(back[i].disc == traces[i].disc && back[i].segments.size() == traces[i].segments.size() &&
                   back[i].dimension == traces[i].dimension);
        for (std::size_t k = 0; k < back[i].segments.size(); ++k) {
            const TraceSegment &a = back[i].segments[k], &b = traces[i].segments[k];
            FUZZ_CHECK(a.kind == b.kind && a.pivot == b.pivot && a.dir == b.dir && a.support2 == b.support2 &&
                       a.balance == b.balance);
            FUZZ_CHECK(fuzz::same(a.x0, b.x0) && fuzz::same(a.y0, b.y0) && fuzz::same(a.x1, b.x1) &&
                       fuzz::same(a.y1, b.y1) && fuzz::same(a.cx, b.cx) && fuzz::same(a.cy, b.cy) &&
                       fuzz::same(a.radius, b.radius));
            FUZZ_CHECK(fuzz::same(a.z0, b.z0) && fuzz::same(a.z1, b.z1) && fuzz::same(a.cz, b.cz) &&
                       fuzz::same(a.angle, b.angle));
            for (int j = 0; j < 3; ++j) FUZZ_CHECK(fuzz::same(a.e1[j], b.e1[j]) && fuzz::same(a.e2[j], b.e2[j]));
        }
    }
    return 0;
}
