// The sphere engine's neighbour index: the 3D counterpart of GrowingGrid
// (growing_grid.hpp). Columns over the base (x, y), cells of side >= 2 Rmax
// in each direction, so a sphere only touches spheres in its own and the 26
// neighbouring cells; each cell an intrusive singly linked list through one
// int32 per sphere; rows of cells are added as the pile grows upward, so an
// open-top run needs no height up front. The number of columns is bounded
// (max_columns): a base far wider than its spheres need gets wider cells
// rather than a grid that grows with the box. Nothing is allocated per sphere
// beyond amortised growth of flat arrays, which sit on huge pages.
//
// (Kept separate from GrowingGrid on purpose: the 2D grid is tuned for the 2D
// engine's speed and results, and sharing it would touch that hot loop.)
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "memory/huge_pages.hpp"
#include "deposition/cell_lists.hpp"
#include "memory/sliding_vector.hpp"

namespace pourpack::detail {

class SphereGrid {
public:
    /// Cells of side >= min_cell over a width x depth base, at most
    /// max_columns columns in all (both axes shrink in proportion), and
    /// rows of height min_cell.
    SphereGrid(double width, double depth, double min_cell, double max_columns) {
        double fx = std::max(1.0, std::floor(width / min_cell));
        double fy = std::max(1.0, std::floor(depth / min_cell));
        const double cap = std::max(1.0, max_columns);
        if (fx * fy > cap) {
            const double shrink = std::sqrt(cap / (fx * fy));
            fx = std::max(1.0, std::floor(fx * shrink));
            fy = std::max(1.0, std::floor(fy * shrink));
            while (fx * fy > cap && (fx > 1.0 || fy > 1.0)) (fx >= fy ? fx : fy) -= 1.0;
        }
        nx_ = static_cast<std::int64_t>(fx);
        ny_ = static_cast<std::int64_t>(fy);
        columns_ = nx_ * ny_;
        inv_x_ = static_cast<double>(nx_) / width;
        inv_y_ = static_cast<double>(ny_) / depth;
        cell_z_ = min_cell;
        inv_z_ = 1.0 / min_cell;
        last_x_ = static_cast<double>(nx_ - 1);
        last_y_ = static_cast<double>(ny_ - 1);
        column_top_.assign(static_cast<std::size_t>(columns_), -1);
    }

    double cell_z() const noexcept { return cell_z_; }
    std::int64_t nx() const noexcept { return nx_; }
    std::int64_t ny() const noexcept { return ny_; }
    std::int64_t rows() const noexcept { return rows_; }

    // Clamping before the conversion makes truncation equal floor.
    std::int64_t column_x(double x) const noexcept {
        return static_cast<std::int64_t>(std::clamp(x * inv_x_, 0.0, last_x_));
    }
    std::int64_t column_y(double y) const noexcept {
        return static_cast<std::int64_t>(std::clamp(y * inv_y_, 0.0, last_y_));
    }
    /// Periodic boxes: the unwrapped column of any abscissa u (u < 0 or
    /// u >= width included), floor(u / cell width). Column c + k nx is
    /// column c seen through the image shifted by k widths; the cell width
    /// is width / nx exactly, so the images tile the line without a seam.
    std::int64_t unwrapped_x(double u) const noexcept { return static_cast<std::int64_t>(std::floor(u * inv_x_)); }
    std::int64_t unwrapped_y(double u) const noexcept { return static_cast<std::int64_t>(std::floor(u * inv_y_)); }

    /// Row of height z, clamped to [0, rows) (-1 when the grid is empty).
    /// NaN-safe: a NaN height gives row 0.
    std::int64_t row_of(double z) const noexcept {
        if (rows_ == 0) return -1;
        const double top = static_cast<double>(rows_ - 1);
        const double v = z * inv_z_;
        return static_cast<std::int64_t>(v >= top ? top : (v > 0.0 ? v : 0.0));
    }
    /// Highest row holding a sphere among columns [x0, x1] x [y0, y1], or -1.
    std::int64_t top_row(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1) const noexcept {
#if defined(__SSE2__)
        // A line of up to 4 columns in one load of 4 (never past the line's
        // end: shifted left near it), the lanes outside [x0, x1] set to -1;
        // SSE2 has no 32-bit max, so a compare and a select.
        if (x1 - x0 < 4 && nx_ >= 4) {
            const std::int64_t start = std::min(x0, nx_ - 4);
            const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
            const __m128i outside =
                _mm_or_si128(_mm_cmplt_epi32(lane, _mm_set1_epi32(static_cast<int>(x0 - start))),
                             _mm_cmpgt_epi32(lane, _mm_set1_epi32(static_cast<int>(x1 - start))));
            auto larger = [](__m128i a, __m128i b) {
                const __m128i gt = _mm_cmpgt_epi32(a, b);
                return _mm_or_si128(_mm_and_si128(gt, a), _mm_andnot_si128(gt, b));
            };
            __m128i t = _mm_set1_epi32(-1);
            const std::int32_t* col = column_top_.data() + y0 * nx_ + start;
            for (std::int64_t cy = y0; cy <= y1; ++cy, col += nx_)
                t = larger(t, _mm_or_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(col)), outside));
            t = larger(t, _mm_shuffle_epi32(t, _MM_SHUFFLE(1, 0, 3, 2)));
            t = larger(t, _mm_shuffle_epi32(t, _MM_SHUFFLE(2, 3, 0, 1)));
            return _mm_cvtsi128_si32(t);
        }
#endif
        std::int64_t t = -1;
        for (std::int64_t cy = y0; cy <= y1; ++cy) {
            const std::int32_t* col = column_top_.data() + cy * nx_;
            for (std::int64_t cx = x0; cx <= x1; ++cx) t = std::max<std::int64_t>(t, col[cx]);
        }
        return t;
    }

    /// top_row over unwrapped columns [x0, x1] x [y0, y1] (periodic boxes).
    std::int64_t top_row_wrapped(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1) const noexcept {
        std::int64_t t = -1;
        const std::int64_t wx = std::min(x1 - x0 + 1, nx_), wy = std::min(y1 - y0 + 1, ny_);
        const std::int64_t cx0 = wrap(x0, nx_), cy0 = wrap(y0, ny_);
        for (std::int64_t j = 0, cy = cy0; j < wy; ++j, cy = cy + 1 == ny_ ? 0 : cy + 1) {
            const std::int32_t* col = column_top_.data() + cy * nx_;
            for (std::int64_t i = 0, cx = cx0; i < wx; ++i, cx = cx + 1 == nx_ ? 0 : cx + 1)
                t = std::max<std::int64_t>(t, col[cx]);
        }
        return t;
    }

    /// Room for `spheres` spheres and `rows` rows of cells (an estimate: both
    /// still grow if it is exceeded).
    void reserve(std::size_t spheres, std::size_t rows) {
        next_.reserve(spheres);
        head_.reserve(rows * static_cast<std::size_t>(columns_));
    }

    /// Adds sphere `id` with centre (x, y, z); ids are consecutive from 0.
    void insert(std::int32_t id, double x, double y, double z) {
        const std::int64_t c = column_y(y) * nx_ + column_x(x);
        const double v = std::max(0.0, z) * inv_z_;
        const auto r = std::max(static_cast<std::int64_t>(std::min(v, 4e18)), row_base_);
        if (r >= rows_) {
            rows_ = r + 1;
            head_.resize(static_cast<std::size_t>(rows_ * columns_), -1);
        }
        const auto cell = static_cast<std::size_t>(r * columns_ + c);
        assert(static_cast<std::size_t>(id) == next_.size());
        next_.push_back(head_[cell]);
        head_[cell] = id;
        auto& top = column_top_[static_cast<std::size_t>(c)];
        top = std::max<std::int32_t>(top, static_cast<std::int32_t>(r));
    }

    /// Forgets the spheres with ids below k (streaming, issue 15: they are
    /// never looked at again) and the rows of cells below height `floor`,
    /// which must be at or below every sphere kept and every sphere inserted
    /// later. Scans see the grid as if those spheres had never been added.
    void evict_before(std::int32_t k, double floor) {
        cut_cell_lists(head_, next_, row_base_ * columns_, rows_ * columns_, k);
        next_.drop_before(static_cast<std::size_t>(k));
        const double v = std::max(0.0, floor) * inv_z_;
        row_base_ = std::clamp(static_cast<std::int64_t>(std::min(v, 4e18)), row_base_, rows_);
        head_.drop_before(static_cast<std::size_t>(row_base_ * columns_));
    }
    /// The first row kept (rows below it were evicted and are empty).
    std::int64_t row_base() const noexcept { return row_base_; }

    /// Calls f(id) for every sphere in the cells [x0, x1] x [y0, y1] of row `row`.
    template <class F>
    void for_each(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1, std::int64_t row,
                  F&& f) const {
        if (row < row_base_) return;  // evicted: empty
        // Local copies of the array pointers: f may store through int32
        // pointers, after which the compiler would reload the members.
        const std::int32_t* const next = next_.origin();
        const std::int32_t* line = head_.origin() + row * columns_ + y0 * nx_;
        for (std::int64_t cy = y0; cy <= y1; ++cy, line += nx_)
            for (std::int64_t cx = x0; cx <= x1; ++cx)
                for (std::int32_t id = line[cx]; id >= 0; id = next[id]) f(id);
    }

    /// Most ids for_each_chunk hands over at once.
    static constexpr int kChunk = 64;

    /// The same ids in the same order, handed to f(ids, n) in chunks of at
    /// most kChunk, so that the caller's filter is a flat loop. With at most
    /// 64 cells, the lists' heads are read first and the first record of
    /// each (in `records`) and its link prefetched, so that the cache misses
    /// of a row of cells overlap instead of queueing.
    template <class Record, class F>
    [[gnu::always_inline]] void for_each_chunk(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1,
                                               std::int64_t row, const Record* records, F&& f) const {
        if (row < row_base_) return;  // evicted: empty
        const std::int32_t* const next = next_.origin();
        const std::int32_t* line = head_.origin() + row * columns_ + y0 * nx_;
        std::int32_t ids[kChunk];
        int n = 0;
        auto walk = [&](std::int32_t id) {
            for (; id >= 0; id = next[id]) {
                ids[n++] = id;
                if (n == kChunk) f(static_cast<const std::int32_t*>(ids), n), n = 0;
            }
        };
        constexpr std::int64_t kFirst = 64;
        if ((y1 - y0 + 1) * (x1 - x0 + 1) > kFirst) {
            for (std::int64_t cy = y0; cy <= y1; ++cy, line += nx_)
                for (std::int64_t cx = x0; cx <= x1; ++cx) walk(line[cx]);
            if (n > 0) f(static_cast<const std::int32_t*>(ids), n);
            return;
        }
        std::int32_t first[kFirst];
        // Addresses as integers: an empty cell (id -1) prefetches the slot
        // just before each array, which is harmless (a prefetch never faults)
        // and cheaper than selecting a valid one; no pointer is formed.
        const auto base = reinterpret_cast<std::uintptr_t>(records);
        const auto link = reinterpret_cast<std::uintptr_t>(next);
        int m = 0;
#if defined(__SSE2__)
        // Up to 4 cells of a line at once (never past the line's end): a
        // mask of the non-empty ones, taken in order of x.
        const std::int64_t w = x1 - x0 + 1;
        if (w <= 4 && x0 + 4 <= nx_) {
            const int lanes = (1 << w) - 1;
            const __m128i empty = _mm_set1_epi32(-1);
            for (std::int64_t cy = y0; cy <= y1; ++cy, line += nx_) {
                const std::int32_t* cell = line + x0;
                const __m128i h = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cell));
                int bits = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(h, empty))) & lanes;
                while (bits) {
                    const std::int32_t id = cell[__builtin_ctz(static_cast<unsigned>(bits))];
                    bits &= bits - 1;
                    const auto off = static_cast<std::uintptr_t>(id);
                    __builtin_prefetch(reinterpret_cast<const void*>(base + off * sizeof(Record)));
                    __builtin_prefetch(reinterpret_cast<const void*>(link + off * sizeof(std::int32_t)));
                    first[m++] = id;
                }
            }
        } else
#endif
        for (std::int64_t cy = y0; cy <= y1; ++cy, line += nx_)
            for (std::int64_t cx = x0; cx <= x1; ++cx) {
                const std::int32_t id = line[cx];
                const auto off = static_cast<std::uintptr_t>(static_cast<std::intptr_t>(id));
                __builtin_prefetch(reinterpret_cast<const void*>(base + off * sizeof(Record)));
                __builtin_prefetch(reinterpret_cast<const void*>(link + off * sizeof(std::int32_t)));
                first[m] = id;
                m += id >= 0;
            }
        for (int k = 0; k < m; ++k) walk(first[k]);
        if (n > 0) f(static_cast<const std::int32_t*>(ids), n);
    }

    /// Prefetch hints for a scan to come over columns [x0, x1] x [y0, y1]
    /// and their top two occupied rows: stage 0 pulls in the cells' list
    /// heads, stage 1 (run later, the heads in cache by then) the first
    /// record of each list (`records`, `stride` bytes apart) and its link.
    /// Reads and prefetches only: no effect on any result.
    void prefetch_top(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1, int stage,
                      const void* records, std::size_t stride) const noexcept {
        const std::int64_t top = top_row(x0, x1, y0, y1);
        if (top < 0) return;
        const char* const base = static_cast<const char*>(records);
        const std::int32_t* const next = next_.origin();
        for (std::int64_t row = top; row >= std::max<std::int64_t>(row_base_, top - 1); --row) {
            const std::int32_t* line = head_.origin() + row * columns_ + y0 * nx_;
            for (std::int64_t cy = y0; cy <= y1; ++cy, line += nx_) {
                if (stage == 0) {
                    __builtin_prefetch(line + x0);
                    __builtin_prefetch(line + x1);
                    continue;
                }
                for (std::int64_t cx = x0; cx <= x1; ++cx) {
                    const std::int32_t id = line[cx];
                    if (id < 0) continue;
                    __builtin_prefetch(base + static_cast<std::size_t>(id) * stride);
                    __builtin_prefetch(next + id);
                }
            }
        }
    }

    /// Periodic boxes: calls f(id, sx, sy) for every sphere in the unwrapped
    /// columns [x0, x1] x [y0, y1] of row `row`, with (sx, sy) the shift of
    /// the image seen there (k * period_x, l * period_y). A range wider than
    /// the grid visits a column once per image it covers.
    template <class F>
    void for_each_wrapped(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1, std::int64_t row,
                          double period_x, double period_y, F&& f) const {
        if (row < row_base_) return;  // evicted: empty
        const std::int32_t* const next = next_.origin();
        const std::int32_t* const plane = head_.origin() + row * columns_;
        for (std::int64_t uy = y0; uy <= y1; ++uy) {
            const std::int64_t cy = wrap(uy, ny_);
            const double sy = static_cast<double>((uy - cy) / ny_) * period_y;
            const std::int32_t* line = plane + cy * nx_;
            std::int64_t cx = wrap(x0, nx_), kx = (x0 - cx) / nx_;
            double sx = static_cast<double>(kx) * period_x;
            for (std::int64_t ux = x0; ux <= x1; ++ux) {
                for (std::int32_t id = line[cx]; id >= 0; id = next[id]) f(id, sx, sy);
                if (++cx == nx_) cx = 0, sx = static_cast<double>(++kx) * period_x;
            }
        }
    }

private:
    /// u mod n in [0, n).
    static std::int64_t wrap(std::int64_t u, std::int64_t n) noexcept {
        const std::int64_t m = u % n;
        return m < 0 ? m + n : m;
    }

    std::int64_t nx_ = 1, ny_ = 1, columns_ = 1;
    std::int64_t rows_ = 0;
    std::int64_t row_base_ = 0;  // rows below it were evicted (empty)
    double inv_x_ = 1.0, inv_y_ = 1.0;
    double cell_z_ = 1.0, inv_z_ = 1.0;
    double last_x_ = 0.0, last_y_ = 0.0;
    SlidingVector<std::int32_t> head_;      // rows_ * columns_, row-major, x fastest
    SlidingVector<std::int32_t> next_;      // per sphere
    std::vector<std::int32_t> column_top_;  // per column, highest occupied row
};

}  // namespace pourpack::detail
