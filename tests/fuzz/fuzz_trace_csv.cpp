// trace.csv (io::read_trace_csv). An accepted file must give traces that
// keep the format's rules and write back and read back bit for bit.
#include <cmath>

#include "fuzz_support.hpp"
#include "pourpack/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("trace.csv");
    static const std::string out = fuzz::scratch("trace-again.csv");
    fuzz::write_file(in, data, size);
    std::vector<DiscTrace> traces;
    if (!fuzz::accepts(in, [&] { traces = io::read_trace_csv(in); })) return 0;
    for (const DiscTrace& t : traces) {
        FUZZ_CHECK(!t.segments.empty());
        for (std::size_t k = 0; k < t.segments.size(); ++k) {
            const TraceSegment& s = t.segments[k];
            const bool roll = s.kind == TraceSegment::Kind::Roll;
            FUZZ_CHECK(k == 0 ? !roll && std::isinf(s.y0) : std::isfinite(s.y0));
            FUZZ_CHECK(std::isfinite(s.x0) && std::isfinite(s.x1) && std::isfinite(s.y1));
            FUZZ_CHECK(roll ? s.pivot >= 0 && static_cast<std::uint64_t>(s.pivot) < t.disc : s.pivot == -1);
            FUZZ_CHECK(roll ? (s.dir == 1 || s.dir == -1) && s.radius > 0.0 : s.dir == 0);
        }
    }
    io::write_trace_csv(out, traces);
    const std::vector<DiscTrace> back = io::read_trace_csv(out);
    FUZZ_CHECK(back.size() == traces.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        FUZZ_CHECK(back[i].disc == traces[i].disc && back[i].segments.size() == traces[i].segments.size());
        for (std::size_t k = 0; k < back[i].segments.size(); ++k) {
            const TraceSegment &a = back[i].segments[k], &b = traces[i].segments[k];
            FUZZ_CHECK(a.kind == b.kind && a.pivot == b.pivot && a.dir == b.dir);
            FUZZ_CHECK(fuzz::same(a.x0, b.x0) && fuzz::same(a.y0, b.y0) && fuzz::same(a.x1, b.x1) &&
                       fuzz::same(a.y1, b.y1) && fuzz::same(a.cx, b.cx) && fuzz::same(a.cy, b.cy) &&
                       fuzz::same(a.radius, b.radius));
        }
    }
    return 0;
}
