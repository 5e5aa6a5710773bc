// What every ContactGraph a reader returns must satisfy, and its round trip
// through the writers.
#pragma once

#include <algorithm>

#include "fuzz_support.hpp"
#include "pourpack/contacts.hpp"

namespace fuzz {

inline void check_graph(const pourpack::ContactGraph& g) {
    using pourpack::Edge;
    FUZZ_CHECK(g.dimension() == 2 || g.dimension() == 3);
    FUZZ_CHECK(g.nodes() == g.discs() + static_cast<std::size_t>(2 * g.dimension()));
    const auto& e = g.edges();
    for (std::size_t k = 0; k < e.size(); ++k) {
        FUZZ_CHECK(e[k].row > e[k].col);
        FUZZ_CHECK(e[k].row < g.nodes());
        FUZZ_CHECK(e[k].col < g.discs());  // no wall-wall pair
        if (k > 0) FUZZ_CHECK(e[k - 1].row < e[k].row || (e[k - 1].row == e[k].row && e[k - 1].col < e[k].col));
    }
    // The consumers' views (sized by the discs: only for plausible counts).
    if (g.discs() <= (std::size_t{1} << 20)) {
        const auto f = g.coordination();
        FUZZ_CHECK(f.size() == g.discs());
        std::size_t disc_pairs = 0;
        for (const Edge& x : e) disc_pairs += x.row < g.discs();
        std::size_t sum = 0;
        for (const auto v : f) sum += v;
        FUZZ_CHECK(sum == 2 * disc_pairs);
        const auto w = g.wall_contacts();
        std::size_t walls = 0;
        for (const auto v : w) walls += v;
        FUZZ_CHECK(walls == e.size() - disc_pairs);
    }
}

inline bool same_graph(const pourpack::ContactGraph& a, const pourpack::ContactGraph& b) {
    return a.discs() == b.discs() && a.dimension() == b.dimension() && a.edges() == b.edges();
}

}  // namespace fuzz
