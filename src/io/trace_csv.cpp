// trace.csv: the paths recorded by `generate --trace`, one row per segment.
//
// Discs (2D), 12 columns:
//   disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir
// disc and pivot are 1-based ids as in particles.csv (pivot 0 for a fall),
// segments count from 1 for each disc, kind is fall or roll, numbers as
// printf("%.17g"); the first fall starts at y0 = inf.
//
// Spheres (3D), 23 columns:
//   sphere,segment,kind,x0,y0,z0,x1,y1,z1,support,support2,cx,cy,cz,radius,
//   e1x,e1y,e1z,e2x,e2y,e2z,angle,balance
// kind is fall, meridian (a roll on one support) or circle (a roll on two);
// support is the 1-based id of the (first) support, 0 for a fall; support2
// the second support of a circle, an earlier sphere's id or a side wall
// (left, right, front, back), 0 otherwise; a roll's arc is
// c(s) = (cx, cy, cz) + radius (cos s e1 + sin s e2), s in [0, angle]
// (trace.hpp); balance is 1 when the roll leaves an exact balance along a
// drawn direction, else 0. The first fall starts at z0 = inf; a fall's arc
// columns are 0. The header tells the two apart; a file without rows has the
// header of its packing's dimension (write_trace_csv is given it: a 3D run
// whose traced spheres were never placed still gets the 3D header).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/wall.hpp"

namespace pourpack::io {

using detail::bad_line;

namespace {

constexpr std::string_view kDiscTraceHeader = "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir";
constexpr std::size_t kDiscTraceColumns = 12;
constexpr std::string_view kSphereTraceHeader =
    "sphere,segment,kind,x0,y0,z0,x1,y1,z1,support,support2,cx,cy,cz,radius,e1x,e1y,e1z,e2x,e2y,e2z,angle,balance";
constexpr std::size_t kSphereTraceColumns = 23;

constexpr Wall kSideWalls[4] = {Wall::Left, Wall::Right, Wall::Front, Wall::Back};

bool is_side_wall(std::int64_t partner) {
    for (const Wall w : kSideWalls)
        if (partner == wall_partner(w)) return true;
    return false;
}

void write_2d(detail::AtomicFile& file, const DiscTrace& t) {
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

void write_3d(detail::AtomicFile& file, const DiscTrace& t) {
    for (std::size_t k = 0; k < t.segments.size(); ++k) {
        const TraceSegment& s = t.segments[k];
        const bool roll = s.kind == TraceSegment::Kind::Roll;
        file.put_uint(t.disc + 1);
        file.put(',');
        file.put_uint(k + 1);
        file.append(!roll ? ",fall," : s.support2 == -1 ? ",meridian," : ",circle,");
        for (const double v : {s.x0, s.y0, s.z0, s.x1, s.y1, s.z1}) {
            file.put_double(v);
            file.put(',');
        }
        file.put_uint(roll ? static_cast<std::uint64_t>(s.pivot) + 1 : 0);
        file.put(',');
        if (s.support2 >= 0) file.put_uint(static_cast<std::uint64_t>(s.support2) + 1);
        else if (s.support2 == -1) file.put('0');
        else file.append(wall_name(partner_wall(static_cast<std::int32_t>(s.support2))));
        for (const double v : {s.cx, s.cy, s.cz, s.radius, s.e1[0], s.e1[1], s.e1[2], s.e2[0], s.e2[1], s.e2[2],
                               s.angle}) {
            file.put(',');
            file.put_double(v);
        }
        file.append(s.balance ? ",1\n" : ",0\n");
    }
}

/// Appends segment s of particle `id` (1-based) numbered `segment`, checking
/// that the particles' segments come 1, 2, ... in order.
void append(std::vector<DiscTrace>& traces, std::uint64_t id, std::uint64_t segment, const TraceSegment& s,
            int dimension, const std::string& path, std::size_t k, const char* noun) {
    if (traces.empty() || traces.back().disc != id - 1) {
        if (segment != 1)
            bad_line(path, k, std::string(noun) + " " + std::to_string(id) + " does not start at segment 1");
        traces.push_back({id - 1, {}, dimension});
    } else if (segment != traces.back().segments.size() + 1) {
        bad_line(path, k,
                 "segment " + std::to_string(segment) + " out of order, expected " +
                     std::to_string(traces.back().segments.size() + 1));
    }
    traces.back().segments.push_back(s);
}

/// The head of a row, shared by both layouts: exactly `columns` fields
/// (split into f), the particle's id (named by `noun`, "disc" or "sphere")
/// and its segment number, both positive.
struct RowHead {
    std::uint64_t id = 0;
    std::uint64_t segment = 0;
};

RowHead read_row_head(std::string_view line, std::string_view* f, std::size_t columns, const char* noun,
                      const std::string& path, std::size_t k) {
    const std::size_t count = detail::split_fields(line, f, columns);
    if (count > columns) bad_line(path, k, "more than " + std::to_string(columns) + " columns");
    if (count != columns)
        bad_line(path, k, "expected " + std::to_string(columns) + " columns, found " + std::to_string(count));
    RowHead head;
    if (!detail::parse_uint(f[0], head.id) || head.id == 0)
        bad_line(path, k, std::string(noun) + " " + detail::quote(f[0]) + " is not a positive integer");
    if (!detail::parse_uint(f[1], head.segment) || head.segment == 0)
        bad_line(path, k, "segment " + detail::quote(f[1]) + " is not a positive integer");
    return head;
}

/// The row's numbers: numbers[j] from field at[j], named names[j], finite,
/// but the start height numbers[start] (y0, z0) of a first fall, which is
/// +inf (from above everything): the first-fall rule, checked here.
template <std::size_t N>
void read_numbers(const std::string_view* f, double* const (&numbers)[N], const char* const (&names)[N],
                  const std::size_t (&at)[N], std::size_t start, const RowHead& head, bool roll,
                  const std::string& path, std::size_t k) {
    for (std::size_t j = 0; j < N; ++j) {
        const std::string_view v = f[at[j]];
        if (!detail::parse_double(v, *numbers[j]))
            bad_line(path, k, std::string(names[j]) + " " + detail::quote(v) + " is not a number");
        const bool may_be_inf = j == start && head.segment == 1 && !roll;
        if (!std::isfinite(*numbers[j]) && !(may_be_inf && *numbers[j] > 0.0))
            bad_line(path, k, std::string(names[j]) + " " + detail::quote(v) + " is not finite");
    }
    if (head.segment == 1 && (roll || !std::isinf(*numbers[start])))
        bad_line(path, k, "segment 1 is not a fall from " + std::string(names[start]) + " = inf");
}

void read_2d(detail::LineReader& reader, const std::string& path, std::vector<DiscTrace>& traces) {
    std::string_view line;
    std::string_view f[kDiscTraceColumns];
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        const RowHead head = read_row_head(line, f, kDiscTraceColumns, "disc", path, k);
        const std::uint64_t disc = head.id, segment = head.segment;
        std::uint64_t pivot = 0;
        TraceSegment s;
        if (f[2] == "roll") s.kind = TraceSegment::Kind::Roll;
        else if (f[2] != "fall") bad_line(path, k, "kind " + detail::quote(f[2]) + " is not fall or roll");
        const bool roll = s.kind == TraceSegment::Kind::Roll;
        double* const numbers[7] = {&s.x0, &s.y0, &s.x1, &s.y1, &s.cx, &s.cy, &s.radius};
        static constexpr const char* names[7] = {"x0", "y0", "x1", "y1", "cx", "cy", "radius"};
        static constexpr std::size_t at[7] = {3, 4, 5, 6, 8, 9, 10};
        read_numbers(f, numbers, names, at, 1, head, roll, path, k);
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
        append(traces, disc, segment, s, 2, path, k, "disc");
    }
}

void read_3d(detail::LineReader& reader, const std::string& path, std::vector<DiscTrace>& traces) {
    std::string_view line;
    std::string_view f[kSphereTraceColumns];
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        const RowHead head = read_row_head(line, f, kSphereTraceColumns, "sphere", path, k);
        const std::uint64_t sphere = head.id, segment = head.segment;
        std::uint64_t support = 0;
        TraceSegment s;
        const bool circle = f[2] == "circle";
        if (circle || f[2] == "meridian") s.kind = TraceSegment::Kind::Roll;
        else if (f[2] != "fall") bad_line(path, k, "kind " + detail::quote(f[2]) + " is not fall, meridian or circle");
        const bool roll = s.kind == TraceSegment::Kind::Roll;
        double* const numbers[17] = {&s.x0,    &s.y0,    &s.z0,    &s.x1,    &s.y1,    &s.z1,
                                     &s.cx,    &s.cy,    &s.cz,    &s.radius, &s.e1[0], &s.e1[1],
                                     &s.e1[2], &s.e2[0], &s.e2[1], &s.e2[2], &s.angle};
        static constexpr const char* names[17] = {"x0", "y0", "z0",  "x1",  "y1",  "z1",  "cx",  "cy",   "cz",
                                                  "radius", "e1x", "e1y", "e1z", "e2x", "e2y", "e2z", "angle"};
        static constexpr std::size_t at[17] = {3, 4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21};
        read_numbers(f, numbers, names, at, 2, head, roll, path, k);
        // A fall has support 0; a roll rests on a sphere placed before this one.
        if (!detail::parse_uint(f[9], support) || (roll && (support == 0 || support >= sphere)) ||
            (!roll && support != 0))
            bad_line(path, k,
                     "support " + detail::quote(f[9]) + (roll ? " is not the id of an earlier sphere (1.." +
                                                                    std::to_string(sphere - 1) + ")"
                                                              : " is not 0 (a fall has no support)"));
        s.pivot = static_cast<std::int64_t>(support) - 1;  // support < sphere <= 2^64 - 1, and 0 for a fall
        // support2: 0 (fall, meridian), or an earlier sphere other than
        // support, or a side wall (circle).
        std::uint64_t second = 0;
        bool named = false;
        for (const Wall w : kSideWalls)
            if (f[10] == wall_name(w)) s.support2 = wall_partner(w), named = true;
        const bool number = !named && detail::parse_uint(f[10], second);
        if (number) s.support2 = static_cast<std::int64_t>(second) - 1;
        const bool sound = circle ? named || (number && second != 0 && second < sphere && second != support)
                                  : number && second == 0;
        if (!sound)
            bad_line(path, k,
                     "support2 " + detail::quote(f[10]) +
                         (circle ? " is not an earlier sphere other than the support (1.." +
                                       std::to_string(sphere - 1) + ") or a side wall (left, right, front, back)"
                                 : " is not 0 (only a circle roll has a second support)"));
        if (roll && !(s.radius > 0.0 && s.angle >= 0.0 && s.angle < std::numbers::pi))
            bad_line(path, k,
                     "a roll needs a radius > 0 and an angle in [0, pi), found radius " + detail::quote(f[14]) +
                         " and angle " + detail::quote(f[21]));
        if (f[22] == "1") s.balance = true;
        else if (f[22] != "0") bad_line(path, k, "balance " + detail::quote(f[22]) + " is not 0 or 1");
        if (!roll && s.balance) bad_line(path, k, "balance " + detail::quote(f[22]) + " of a fall is not 0");
        append(traces, sphere, segment, s, 3, path, k, "sphere");
    }
}

}  // namespace

void write_trace_csv(const std::string& path, const std::vector<DiscTrace>& traces, int packing_dimension) {
    if (packing_dimension != 0 && packing_dimension != 2 && packing_dimension != 3)
        throw InputError("cannot write '" + path + "': dimension " + std::to_string(packing_dimension) +
                         " (expected 2 or 3)");
    const int dimension = packing_dimension != 0 ? packing_dimension : traces.empty() ? 2 : traces.front().dimension;
    for (const DiscTrace& t : traces)
        if (t.dimension != dimension || (dimension != 2 && dimension != 3))
            throw InputError("cannot write '" + path + "': paths of " + std::to_string(dimension) + "D and " +
                             std::to_string(t.dimension) + "D particles in one trace.csv");
    for (const DiscTrace& t : traces)
        for (const TraceSegment& s : t.segments)
            if (dimension == 3 && s.support2 < -1 && !is_side_wall(s.support2))
                throw InputError("cannot write '" + path + "': sphere " + std::to_string(t.disc + 1) +
                                 " has a second support " + std::to_string(s.support2) + " that is no side wall");
    detail::AtomicFile file(path);
    file.append(dimension == 3 ? kSphereTraceHeader : kDiscTraceHeader);
    file.put('\n');
    for (const DiscTrace& t : traces) {
        if (dimension == 3) write_3d(file, t);
        else write_2d(file, t);
    }
    file.commit();
}

std::vector<DiscTrace> read_trace_csv(const std::string& path) {
    detail::LineReader reader(path);
    std::string_view line;
    const std::string expected = "expected the header '" + std::string(kDiscTraceHeader) + "' (discs) or '" +
                                 std::string(kSphereTraceHeader) + "' (spheres)";
    if (!reader.next(line)) bad_line(path, 1, "empty file, " + expected);
    std::vector<DiscTrace> traces;
    if (line == kDiscTraceHeader) read_2d(reader, path, traces);
    else if (line == kSphereTraceHeader) read_3d(reader, path, traces);
    else bad_line(path, 1, expected + ", found " + detail::quote(line));
    return traces;
}

}  // namespace pourpack::io
