// Private: the union-find of the Newman-Ziff sweep, of conduction (and of the
// cluster colouring of the pictures), in flat arrays. Each root carries its
// cluster's size (in discs) and a set of terminal bits: the walls the cluster
// touches (bit wall_bit(w), the Wall's value, 0..5: all six walls of a 3D
// box) and the periodic axes it wraps around (wrap_bit(axis), bits 6 and 7).
// Walls are flags rather than nodes, so a cluster never connects *through* a
// wall: a side wall cannot short-circuit the floor to the lid.
//
// With periodic side axes (SPEC section 7) the union-find also keeps offsets:
// each disc's image shift relative to its parent (integers, in periods of the
// axis), so that the sum along the path to the root places every disc of a
// cluster in one unwrapped frame, the root's. A contact joining two discs of
// one cluster whose image shift disagrees with the stored ones closes a loop
// around the box: the cluster wraps along the axes where they differ. Integer
// shifts are exact, so the test has no tolerance.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "pourpack/wall.hpp"

namespace pourpack::percolation_detail {

/// The bit of wall w in a cluster's set of walls: bit number = the Wall's value.
constexpr std::uint8_t wall_bit(Wall w) noexcept { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(w)); }
/// The bit of "wraps around side axis `axis`" (0: x, 1: y in 3D).
constexpr std::uint8_t wrap_bit(int axis) noexcept { return static_cast<std::uint8_t>(1u << (6 + axis)); }

inline constexpr std::uint8_t kFloorBit = wall_bit(Wall::Floor);
inline constexpr std::uint8_t kLeftBit = wall_bit(Wall::Left);
inline constexpr std::uint8_t kRightBit = wall_bit(Wall::Right);
inline constexpr std::uint8_t kFrontBit = wall_bit(Wall::Front);
inline constexpr std::uint8_t kBackBit = wall_bit(Wall::Back);
inline constexpr std::uint8_t kLidBit = wall_bit(Wall::Lid);
inline constexpr std::uint8_t kVerticalBits = kFloorBit | kLidBit;
inline constexpr std::uint8_t kHorizontalBits = kLeftBit | kRightBit;
inline constexpr std::uint8_t kDepthBits = kFrontBit | kBackBit;
inline constexpr std::uint8_t kWrapXBit = wrap_bit(0);
inline constexpr std::uint8_t kWrapYBit = wrap_bit(1);

/// Image shift along the (at most two) periodic side axes, in periods.
using Shift = std::array<std::int32_t, 2>;

constexpr Shift operator+(Shift a, Shift b) noexcept { return {a[0] + b[0], a[1] + b[1]}; }
constexpr Shift operator-(Shift a, Shift b) noexcept { return {a[0] - b[0], a[1] - b[1]}; }

class UnionFind {
public:
    /// `offsets`: keep the image shifts (periodic boxes).
    explicit UnionFind(std::size_t n, bool offsets = false)
        : parent_(n), size_(n, 0), walls_(n, 0), shift_(offsets ? n : 0, Shift{0, 0}) {}

    bool tracks_offsets() const noexcept { return !shift_.empty(); }

    /// Makes i a cluster of its own: one disc touching `walls`.
    void make(std::uint32_t i, std::uint8_t walls) noexcept {
        parent_[i] = i;
        size_[i] = 1;
        walls_[i] = walls;
        if (!shift_.empty()) shift_[i] = Shift{0, 0};
    }

    /// Root of i, with path halving (every other node on the path is pointed
    /// at its grandparent): near-constant amortised time with union by size.
    std::uint32_t find(std::uint32_t i) noexcept {
        if (!shift_.empty()) {
            Shift s{0, 0};
            return find(i, s);
        }
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    }

    /// Root of i and, in `to_root`, i's image shift in the root's frame (the
    /// sum of the shifts along the path), halving the path on the way.
    std::uint32_t find(std::uint32_t i, Shift& to_root) noexcept {
        to_root = Shift{0, 0};
        while (parent_[i] != i) {
            const std::uint32_t p = parent_[i];
            if (parent_[p] != p) {
                shift_[i] = shift_[i] + shift_[p];
                parent_[i] = parent_[p];
            }
            to_root = to_root + shift_[i];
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

    /// A contact of disc a (shift sa in root ra's frame) with disc b (sb in
    /// rb's frame), b's image across the contact being shifted by k from a's
    /// (in an unwrapped frame b sits at its stored centre plus k periods when
    /// a sits at its own). Merges the clusters with their frames made
    /// consistent, or, when ra == rb and the shifts disagree, marks the
    /// cluster as wrapping along those axes. Returns the root.
    std::uint32_t join(std::uint32_t ra, Shift sa, std::uint32_t rb, Shift sb, Shift k) noexcept {
        // b's shift in ra's frame through this contact.
        const Shift want = sa + k;
        if (ra == rb) {
            const Shift d = want - sb;
            if (d[0] != 0) walls_[ra] |= kWrapXBit;
            if (d[1] != 0) walls_[ra] |= kWrapYBit;
            return ra;
        }
        // Frame of rb relative to ra: every disc j of rb's tree moves from
        // s_j to s_j + (want - sb).
        if (size_[ra] < size_[rb]) {
            parent_[ra] = rb;
            shift_[ra] = sb - want;
            size_[rb] += size_[ra];
            walls_[rb] |= walls_[ra];
            return rb;
        }
        parent_[rb] = ra;
        shift_[rb] = want - sb;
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
    std::vector<Shift> shift_;
};

}  // namespace pourpack::percolation_detail
