// Private helpers of the exchange-format writers (export_*.cpp): the checks
// every writer makes, the closed box the formats need, and the shortest
// decimal form of a double.
#pragma once

#include <charconv>
#include <cstddef>
#include <string>

#include "io/atomic_file.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/container.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::io::detail {

/// Throws InputError unless the graph is the packing's (same particle count
/// and dimension) and the box has a dimension of 2 or 3.
void check_export(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box);

/// The box's height, closed at the highest particle top when the box has no
/// lid (the formats need a finite box); 1 for an empty open box.
double closed_height(const Packing& packing, const Container& box) noexcept;

/// Half the thickness of the thin slab that holds 2D discs in the 3D formats
/// (Rmax, so that every disc lies inside; 0.5 for an empty packing).
double slab_half_thickness(const Packing& packing) noexcept;

/// Appends the shortest decimal text that reads back as exactly `v`.
inline void put_shortest(AtomicFile& out, double v) {
    constexpr std::size_t kMax = 32;
    char* p = out.reserve(kMax);
    const auto res = std::to_chars(p, p + kMax, v);
    out.advance(static_cast<std::size_t>(res.ptr - p));
}

/// Appends "x y z" of particle i, each the shortest text; z = 0 for a disc
/// (the text formats that hold discs in 3D).
inline void put_centre(AtomicFile& out, const Packing& packing, std::size_t i) {
    put_shortest(out, packing.x[i]);
    out.put(' ');
    put_shortest(out, packing.y[i]);
    out.put(' ');
    if (packing.dimension() == 3)
        put_shortest(out, packing.z[i]);
    else
        out.put('0');
}

/// The shortest decimal text of `v`, as a string.
std::string shortest(double v);

}  // namespace pourpack::io::detail
