// The engines' cell grids (growing_grid.hpp, sphere_grid.hpp) keep each
// cell's particles as an intrusive singly linked list: head[cell] is the
// newest id, next[id] the one added before it in the same cell (-1 ends).
// A streaming pour forgets the oldest particles (issue 15): as lists run
// from the newest id down, forgetting ids below k cuts each list at its
// first id below k.
#pragma once

#include <cstdint>

#include "memory/sliding_vector.hpp"

namespace pourpack::detail {

/// Cuts the lists of cells [first, end) before their first id below k.
inline void cut_cell_lists(SlidingVector<std::int32_t>& head, SlidingVector<std::int32_t>& next, std::int64_t first,
                           std::int64_t end, std::int32_t k) {
    std::int32_t* const links = next.origin();
    std::int32_t* const heads = head.origin();
    for (std::int64_t cell = first; cell < end; ++cell) {
        std::int32_t* link = heads + cell;
        while (*link >= k) link = links + *link;
        *link = -1;
    }
}

}  // namespace pourpack::detail
