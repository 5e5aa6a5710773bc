// The deposition engine's neighbour index: a uniform grid of square cells
// (side >= 2 Rmax, so a disc can only touch discs in its own and the eight
// neighbouring cells), each cell an intrusive singly linked list through one
// int32 per disc. Rows are added as the pile grows, so an open-top run needs
// no height up front; nothing is allocated per disc beyond amortised growth of
// flat arrays, which sit on huge pages (memory/huge_pages.hpp).
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

#include "memory/huge_pages.hpp"
#include "deposition/cell_lists.hpp"
#include "memory/sliding_vector.hpp"

namespace pourpack::detail {

class GrowingGrid {
public:
    /// Square cells of side >= min_cell across `width`, at most max_columns
    /// of them: a box much wider than its discs need (ten discs in a box 1e12
    /// wide) gets wider cells rather than a grid that grows with the box.
    GrowingGrid(double width, double min_cell, double max_columns) {
        const double fit = std::clamp(std::floor(width / min_cell), 1.0, std::max(1.0, max_columns));
        columns_ = static_cast<std::int64_t>(fit);
        cell_ = width / static_cast<double>(columns_);
        inv_cell_ = 1.0 / cell_;
        last_column_ = static_cast<double>(columns_ - 1);
        column_top_.assign(static_cast<std::size_t>(columns_), -1);
    }

    double cell() const noexcept { return cell_; }
    std::int64_t columns() const noexcept { return columns_; }
    std::int64_t rows() const noexcept { return rows_; }

    // Clamping before the conversion makes truncation equal floor (and keeps
    // std::floor, a libm call without SSE4.1, out of the hot loops).
    std::int64_t column_of(double x) const noexcept {
        return static_cast<std::int64_t>(std::clamp(x * inv_cell_, 0.0, last_column_));
    }
    /// Periodic boxes: the unwrapped column of any abscissa u (u < 0 or
    /// u >= width included), floor(u / cell). Column c + k columns is column
    /// c seen through the image shifted by k widths; the cell is width /
    /// columns, so the images tile the line with no seam column.
    std::int64_t unwrapped_column(double u) const noexcept { return static_cast<std::int64_t>(std::floor(u * inv_cell_)); }
    /// Row of ordinate y, clamped to [0, rows) (-1 when the grid is empty).
    std::int64_t row_of(double y) const noexcept {
        if (rows_ == 0) return -1;
        return static_cast<std::int64_t>(std::clamp(y * inv_cell_, 0.0, static_cast<double>(rows_ - 1)));
    }
    /// Highest row holding a disc among columns [c0, c1], or -1.
    std::int64_t top_row(std::int64_t c0, std::int64_t c1) const noexcept {
        std::int64_t t = -1;
        for (std::int64_t c = c0; c <= c1; ++c) t = std::max<std::int64_t>(t, column_top_[static_cast<std::size_t>(c)]);
        return t;
    }

    /// top_row over unwrapped columns [c0, c1] (periodic boxes).
    std::int64_t top_row_wrapped(std::int64_t c0, std::int64_t c1) const noexcept {
        std::int64_t t = -1;
        const std::int64_t n = std::min(c1 - c0 + 1, columns_);
        for (std::int64_t i = 0, c = wrap(c0); i < n; ++i, c = c + 1 == columns_ ? 0 : c + 1)
            t = std::max<std::int64_t>(t, column_top_[static_cast<std::size_t>(c)]);
        return t;
    }

    /// Room for `discs` discs and `rows` rows of cells (an estimate: both
    /// still grow if it is exceeded).
    void reserve(std::size_t discs, std::size_t rows) {
        next_.reserve(discs);
        head_.reserve(rows * static_cast<std::size_t>(columns_));
    }

    /// Adds disc `id` with centre (x, y); ids are consecutive from 0 (id is
    /// the number of discs added before). After evict_before, y must be at
    /// or above the floor given there.
    void insert(std::int32_t id, double x, double y) {
        const std::int64_t c = column_of(x);
        const auto r = std::max(static_cast<std::int64_t>(std::max(0.0, y) * inv_cell_), row_base_);
        if (r >= rows_) {
            rows_ = r + 1;
            head_.resize(static_cast<std::size_t>(rows_ * columns_), -1);
        }
        const auto cell = static_cast<std::size_t>(r * columns_ + c);
        assert(static_cast<std::size_t>(id) == next_.size());
        next_.push_back(head_[cell]);  // ids are consecutive: next_[id]
        head_[cell] = id;
        auto& top = column_top_[static_cast<std::size_t>(c)];
        top = std::max<std::int64_t>(top, r);
    }

    /// Forgets the discs with ids below k (streaming, issue 15: they are
    /// never looked at again) and the rows of cells below height `floor`,
    /// which must be at or below every disc kept and every disc inserted
    /// later. Scans see the grid as if those discs had never been added.
    void evict_before(std::int32_t k, double floor) {
        cut_cell_lists(head_, next_, row_base_ * columns_, rows_ * columns_, k);
        next_.drop_before(static_cast<std::size_t>(k));
        const auto low = static_cast<std::int64_t>(std::min(std::max(0.0, floor) * inv_cell_, 4e18));
        row_base_ = std::clamp(low, row_base_, rows_);
        head_.drop_before(static_cast<std::size_t>(row_base_ * columns_));
    }

    /// Calls f(id) for every disc in the cells [c0, c1] x [r0, r1].
    template <class F>
    void for_each(std::int64_t c0, std::int64_t c1, std::int64_t r0, std::int64_t r1, F&& f) const {
        // Local copies of the array pointers: f may store through int32
        // pointers, after which the compiler would reload the members.
        r0 = std::max(r0, row_base_);
        const std::int32_t* const next = next_.origin();
        const std::int32_t* row = head_.origin() + r0 * columns_;
        for (std::int64_t r = r0; r <= r1; ++r, row += columns_)
            for (std::int64_t c = c0; c <= c1; ++c)
                for (std::int32_t id = row[c]; id >= 0; id = next[id]) f(id);
    }

    /// Periodic boxes: calls f(id, shift) for every disc in the unwrapped
    /// columns [c0, c1] of row `row`, shift being the abscissa offset of the
    /// image seen there (k * period). A range wider than the grid visits a
    /// column once per image it covers.
    template <class F>
    void for_each_wrapped(std::int64_t c0, std::int64_t c1, std::int64_t row, double period, F&& f) const {
        if (row < row_base_) return;  // evicted: empty
        const std::int32_t* const next = next_.origin();
        const std::int32_t* const line = head_.origin() + row * columns_;
        std::int64_t c = wrap(c0), k = (c0 - c) / columns_;
        double shift = static_cast<double>(k) * period;
        for (std::int64_t u = c0; u <= c1; ++u) {
            for (std::int32_t id = line[c]; id >= 0; id = next[id]) f(id, shift);
            if (++c == columns_) c = 0, shift = static_cast<double>(++k) * period;
        }
    }

private:
    /// u mod columns, in [0, columns).
    std::int64_t wrap(std::int64_t u) const noexcept {
        const std::int64_t m = u % columns_;
        return m < 0 ? m + columns_ : m;
    }

    std::int64_t columns_ = 1;
    std::int64_t rows_ = 0;
    std::int64_t row_base_ = 0;  // rows below it were evicted (empty)
    double cell_ = 1.0;
    double inv_cell_ = 1.0;
    double last_column_ = 0.0;
    SlidingVector<std::int32_t> head_;      // rows_ * columns_, row-major
    SlidingVector<std::int32_t> next_;      // per disc
    std::vector<std::int64_t> column_top_;  // per column, highest occupied row
};

}  // namespace pourpack::detail
