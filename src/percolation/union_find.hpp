// Private: the union-find of the Newman-Ziff sweep (and of the cluster
// colouring of the pictures), in flat arrays. Each root carries its cluster's
// size (in discs) and the set of walls the cluster touches (bit wall_bit(w)).
// Walls are flags rather than nodes, so a cluster never connects *through* a
// wall: a side wall cannot short-circuit the floor to the lid.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "pourpack/wall.hpp"

namespace pourpack::percolation_detail {

/// The bit of wall w in a cluster's set of walls: bit number = the Wall's value.
constexpr std::uint8_t wall_bit(Wall w) noexcept { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(w)); }

inline constexpr std::uint8_t kFloorBit = wall_bit(Wall::Floor);
inline constexpr std::uint8_t kLeftBit = wall_bit(Wall::Left);
inline constexpr std::uint8_t kRightBit = wall_bit(Wall::Right);
inline constexpr std::uint8_t kLidBit = wall_bit(Wall::Lid);
inline constexpr std::uint8_t kVerticalBits = kFloorBit | kLidBit;
inline constexpr std::uint8_t kHorizontalBits = kLeftBit | kRightBit;

class UnionFind {
public:
    explicit UnionFind(std::size_t n) : parent_(n), size_(n, 0), walls_(n, 0) {}

    /// Makes i a cluster of its own: one disc touching `walls`.
    void make(std::uint32_t i, std::uint8_t walls) noexcept {
        parent_[i] = i;
        size_[i] = 1;
        walls_[i] = walls;
    }

    /// Root of i, with path halving (every other node on the path is pointed
    /// at its grandparent): near-constant amortised time with union by size.
    std::uint32_t find(std::uint32_t i) noexcept {
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    }

    /// Merges two clusters given by their roots (ra != rb); returns the new
    /// root. The smaller tree goes under the larger one.
    std::uint32_t unite_roots(std::uint32_t ra, std::uint32_t rb) noexcept {
        if (size_[ra] < size_[rb]) std::swap(ra, rb);
        parent_[rb] = ra;
        size_[ra] += size_[rb];
        walls_[ra] |= walls_[rb];
        return ra;
    }

    std::uint32_t size(std::uint32_t root) const noexcept { return size_[root]; }
    std::uint8_t walls(std::uint32_t root) const noexcept { return walls_[root]; }
    void add_walls(std::uint32_t root, std::uint8_t walls) noexcept { walls_[root] |= walls; }

private:
    std::vector<std::uint32_t> parent_;
    std::vector<std::uint32_t> size_;
    std::vector<std::uint8_t> walls_;
};

}  // namespace pourpack::percolation_detail
