// trace.csv: the paths recorded by `generate --trace`, one row per segment:
//   disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir
// disc and pivot are 1-based ids as in particles.csv (pivot 0 for a fall),
// segments count from 1 for each disc, kind is fall or roll, numbers as
// printf("%.17g"); the first fall starts at y0 = inf.

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack::io {

using detail::bad_line;

namespace {

constexpr std::string_view kHeader = "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir";
constexpr std::size_t kColumns = 12;

}  // namespace

void write_trace_csv(const std::string& path, const std::vector<DiscTrace>& traces) {
    detail::AtomicFile file(path);
    file.append(kHeader);
    file.put('\n');
    for (const DiscTrace& t : traces) {
        for (std::size_t k = 0; k < t.segments.size(); ++k) {
            const TraceSegment& s = t.segments[k];
            const bool roll = s.kind == TraceSegment::Kind::Roll;
            file.put_uint(t.disc + 1);
            file.put(',');
            file.put_uint(k + 1);
            file.append(roll ? ",roll," : ",fall,");
            for (const double v : {s.x0, s.y0, s.x1, s.y1}) {
                file.put_double(v);
                file.put(',');
            }
            file.put_uint(roll ? static_cast<std::uint64_t>(s.pivot) + 1 : 0);
            for (const double v : {s.cx, s.cy, s.radius}) {
                file.put(',');
                file.put_double(v);
            }
            file.append(s.dir > 0 ? ",1\n" : s.dir < 0 ? ",-1\n" : ",0\n");
        }
    }
    file.commit();
}

std::vector<DiscTrace> read_trace_csv(const std::string& path) {
    detail::LineReader reader(path);
    std::string_view line;
    if (!reader.next(line)) bad_line(path, 1, "empty file, expected the header '" + std::string(kHeader) + "'");
    if (line != kHeader)
        bad_line(path, 1, "expected the header '" + std::string(kHeader) + "', found " + detail::quote(line));
    std::vector<DiscTrace> traces;
    std::string_view f[kColumns];
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        const std::size_t count = detail::split_fields(line, f, kColumns);
        if (count > kColumns) bad_line(path, k, "more than 12 columns");
        if (count != kColumns) bad_line(path, k, "expected 12 columns, found " + std::to_string(count));
        std::uint64_t disc = 0, segment = 0, pivot = 0;
        if (!detail::parse_uint(f[0], disc) || disc == 0)
            bad_line(path, k, "disc " + detail::quote(f[0]) + " is not a positive integer");
        if (!detail::parse_uint(f[1], segment) || segment == 0)
            bad_line(path, k, "segment " + detail::quote(f[1]) + " is not a positive integer");
        TraceSegment s;
        if (f[2] == "roll") s.kind = TraceSegment::Kind::Roll;
        else if (f[2] != "fall") bad_line(path, k, "kind " + detail::quote(f[2]) + " is not fall or roll");
        const bool roll = s.kind == TraceSegment::Kind::Roll;
        double* const numbers[7] = {&s.x0, &s.y0, &s.x1, &s.y1, &s.cx, &s.cy, &s.radius};
        static constexpr const char* names[7] = {"x0", "y0", "x1", "y1", "cx", "cy", "radius"};
        static constexpr std::size_t at[7] = {3, 4, 5, 6, 8, 9, 10};
        for (int j = 0; j < 7; ++j) {
            const std::string_view v = f[at[j]];
            if (!detail::parse_double(v, *numbers[j]))
                bad_line(path, k, std::string(names[j]) + " " + detail::quote(v) + " is not a number");
            // Only the first fall starts at y0 = inf (from above everything).
            const bool may_be_inf = j == 1 && segment == 1 && !roll;
            if (!std::isfinite(*numbers[j]) && !(may_be_inf && *numbers[j] > 0.0))
                bad_line(path, k, std::string(names[j]) + " " + detail::quote(v) + " is not finite");
        }
        if (segment == 1 && (roll || !std::isinf(s.y0)))
            bad_line(path, k, "segment 1 is not a fall from y0 = inf");
        // A fall has pivot 0; a roll turns around a disc placed before this one.
        if (!detail::parse_uint(f[7], pivot) || (roll && (pivot == 0 || pivot >= disc)) || (!roll && pivot != 0))
            bad_line(path, k,
                     "pivot " + detail::quote(f[7]) + (roll ? " is not the id of an earlier disc (1.." +
                                                                  std::to_string(disc - 1) + ")"
                                                            : " is not 0 (a fall has no pivot)"));
        s.pivot = static_cast<std::int64_t>(pivot) - 1;  // pivot < disc <= 2^64 - 1, and 0 for a fall
        if (f[11] == "1") s.dir = 1;
        else if (f[11] == "-1") s.dir = -1;
        else if (f[11] != "0") bad_line(path, k, "dir " + detail::quote(f[11]) + " is not -1, 0 or 1");
        if (roll && (s.dir == 0 || !(s.radius > 0.0)))
            bad_line(path, k, "a roll needs dir -1 or 1 and a radius > 0, found dir " + detail::quote(f[11]) +
                                  " and radius " + detail::quote(f[10]));
        if (!roll && s.dir != 0) bad_line(path, k, "dir " + detail::quote(f[11]) + " of a fall is not 0");
        if (traces.empty() || traces.back().disc != disc - 1) {
            if (segment != 1) bad_line(path, k, "disc " + std::to_string(disc) + " does not start at segment 1");
            traces.push_back({disc - 1, {}});
        } else if (segment != traces.back().segments.size() + 1) {
            bad_line(path, k,
                     "segment " + std::to_string(segment) + " out of order, expected " +
                         std::to_string(traces.back().segments.size() + 1));
        }
        traces.back().segments.push_back(s);
    }
    return traces;
}

}  // namespace pourpack::io
