#include "streaming/reachable_floor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace pourpack::detail {

// A named namespace: the library is compiled in unity batches.
namespace reach_floor {

double voxels_along(double extent, double voxel) { return std::max(1.0, std::ceil(extent / voxel)); }

// Only after ReachableFloor::fits: each axis holds at most kMaxLayerVoxels.
int checked_voxels_along(double extent, double voxel) {
    if (!(extent > 0.0) || !std::isfinite(extent)) throw std::invalid_argument("ReachableFloor: bad box extent");
    return static_cast<int>(voxels_along(extent, voxel));
}

// floor and ceil as integers without a libm call (the marking's inner loop).
long floor_int(double v) {
    const long i = static_cast<long>(v);
    return i - (v < static_cast<double>(i));
}
long ceil_int(double v) {
    const long i = static_cast<long>(v);
    return i + (v > static_cast<double>(i));
}

long wrap_index(long a, long n) {
    a %= n;
    return a < 0 ? a + n : a;
}
// The same for a in [-n, 2n), without a division (the fill's inner loops).
long wrap_near(long a, long n) { return a < 0 ? a + n : a >= n ? a - n : a; }

}  // namespace reach_floor

bool ReachableFloor::fits(const Container& box, double voxel) noexcept {
    const double depth = box.depth > 0.0 ? box.depth : box.width;
    const double layer =
        reach_floor::voxels_along(box.width, voxel) * (box.dimension == 3 ? reach_floor::voxels_along(depth, voxel) : 1.0);
    return layer <= kMaxLayerVoxels;  // false for NaN
}

ReachableFloor::ReachableFloor(const Container& box, double rho_min, double voxel)
    : wrap0_(box.wraps(0)), wrap1_(box.dimension == 3 && box.wraps(1)), dim_(box.dimension) {
    if (dim_ != 2 && dim_ != 3) throw std::invalid_argument("ReachableFloor: dimension must be 2 or 3");
    if (!(rho_min > 0.0) || !(voxel > 0.0))
        throw std::invalid_argument("ReachableFloor: rho_min and voxel must be > 0");
    if (!fits(box, voxel)) throw std::invalid_argument("ReachableFloor: too many voxels a layer");
    n0_ = reach_floor::checked_voxels_along(box.width, voxel);
    h0_ = box.width / n0_;
    const double depth = box.depth > 0.0 ? box.depth : box.width;
    n1_ = dim_ == 3 ? reach_floor::checked_voxels_along(depth, voxel) : 1;
    h1_ = dim_ == 3 ? depth / n1_ : 0.0;
    inv_h0_ = 1.0 / h0_;
    inv_h1_ = dim_ == 3 ? 1.0 / h1_ : 0.0;
    hz_ = voxel;
    rho_min_ = rho_min;
    margin_ = 1e-6 * rho_min;
    // A walled axis: the voxels wholly within rho_min - margin of a wall are
    // blocked (a column of them, (a + 1) h <= rho_min - margin, on each side).
    const auto free_range = [&](int* range, bool wraps, int n, double h) {
        const int slab = wraps ? 0 : static_cast<int>(std::floor((rho_min - margin_) / h));
        range[0] = slab, range[1] = n - 1 - slab;
    };
    free_range(free0_, wrap0_, n0_, h0_);
    free_range(free1_, wrap1_ || dim_ == 2, n1_, h1_);
}

double ReachableFloor::update(std::size_t n, const double* c0, const double* c1, const double* c2,
                              const double* rho) {
    const double* up = dim_ == 3 ? c2 : c1;
    const double inflate = rho_min_ - margin_;
    double top = floor_;
    for (std::size_t i = 0; i < n; ++i) top = std::max(top, up[i] + rho[i] + inflate);
    if (!(top > floor_)) return floor_;  // no ball reaches above the floor

    // The top layer lies above every ball: its voxel centres are higher than
    // any centre's height + R'.
    layers_ = static_cast<int>(static_cast<long>(std::floor(top / hz_)) + 1 - row0_ + 1);
    const std::size_t size = static_cast<std::size_t>(layers_) * n1_ * n0_;
    if (grid_.size() < size) grid_.resize(size);
    std::fill_n(grid_.begin(), size, kBlocked);
    for (std::size_t line = 0; line < size / n0_; ++line) {  // free but the wall slabs
        const int b = static_cast<int>(line % n1_);
        if (b >= free1_[0] && b <= free1_[1] && free0_[0] <= free0_[1])
            std::fill(grid_.data() + line * n0_ + free0_[0], grid_.data() + line * n0_ + free0_[1] + 1, kFree);
    }

    for (std::size_t i = 0; i < n; ++i) {
        if (up[i] + rho[i] + inflate > floor_) mark(c0[i], dim_ == 3 ? c1[i] : 0.0, up[i], rho[i] + inflate);
    }
    fill();
    row0_ += lowest_;
    floor_ = static_cast<double>(row0_) * hz_;
    return floor_;
}

// Blocks the voxels lying wholly in the ball of radius R about (x, y, z): a
// voxel lies in it iff its farthest corner does. Line by line, one square
// root a line: voxels [lo, hi] of a line span [lo h0, (hi + 1) h0].
void ReachableFloor::mark(double x, double y, double z, double R) {
    const auto farthest = [](double c, long i, double h) { return std::max(c - i * h, (i + 1) * h - c); };
    const long k_lo = std::max(row0_, reach_floor::ceil_int((z - R) / hz_));
    const long k_hi = std::min(row0_ + layers_ - 1, reach_floor::floor_int((z + R) / hz_) - 1);
    for (long k = k_lo; k <= k_hi; ++k) {
        const double dz = farthest(z, k, hz_);
        const double q = R * R - dz * dz;
        if (q <= 0.0) continue;
        std::uint8_t* layer = grid_.data() + static_cast<std::size_t>(k - row0_) * n1_ * n0_;
        long b_lo = 0, b_hi = 0;
        if (dim_ == 3) {
            const double wy = std::sqrt(q);
            b_lo = reach_floor::ceil_int((y - wy) * inv_h1_);
            b_hi = reach_floor::floor_int((y + wy) * inv_h1_) - 1;
            if (!wrap1_) b_lo = std::max(b_lo, 0L), b_hi = std::min(b_hi, static_cast<long>(n1_) - 1);
        }
        for (long b = b_lo; b <= b_hi; ++b) {
            const double dy = dim_ == 3 ? farthest(y, b, h1_) : 0.0;
            const double q2 = q - dy * dy;
            if (q2 <= 0.0) continue;
            const double w = std::sqrt(q2);
            const long lo = reach_floor::ceil_int((x - w) * inv_h0_);
            const long hi = reach_floor::floor_int((x + w) * inv_h0_) - 1;
            std::uint8_t* line = layer + (b >= 0 && b < n1_ ? b : reach_floor::wrap_index(b, n1_)) * n0_;
            if (lo >= 0 && hi < n0_) {
                for (long a = lo; a <= hi; ++a) line[a] = kBlocked;  // the common case, short
            } else {
                mark_line(line, lo, hi);
            }
        }
    }
}

// Blocks voxels [lo, hi] of a line (unwrapped indices along axis 0).
void ReachableFloor::mark_line(std::uint8_t* line, long lo, long hi) {
    const long n = n0_;
    if (!wrap0_) {
        lo = std::max(lo, 0L), hi = std::min(hi, n - 1);
    } else if (hi - lo + 1 >= n) {
        lo = 0, hi = n - 1;
    } else if (lo < 0 || hi >= n) {
        const long start = reach_floor::wrap_index(lo, n), end = start + (hi - lo);  // end < 2n
        for (long a = n; a <= end; ++a) line[a - n] = kBlocked;
        lo = start, hi = std::min(end, n - 1);
    }
    for (long a = lo; a <= hi; ++a) line[a] = kBlocked;
}

// Scanline flood fill from the top layer; stops early once layer 0 (the
// previous floor's row) is reached, as nothing lower can be.
void ReachableFloor::fill() {
    const int top = layers_ - 1;
    lowest_ = top;
    stack_.clear();
    for (int b = 0; b < n1_; ++b) push_runs(top, b, 0, n0_ - 1);
    while (!stack_.empty() && lowest_ > 0) {
        const Run r = stack_.back();
        stack_.pop_back();
        for (int dk = -1; dk <= 1; ++dk) {
            const int k = r.k + dk;
            if (k < 0 || k > top) continue;
            for (int db = -1; db <= 1; ++db) {
                if (dk == 0 && db == 0) continue;
                int b = r.b + db;
                if (b < 0 || b >= n1_) {
                    if (!wrap1_) continue;
                    b = b < 0 ? n1_ - 1 : 0;
                }
                push_runs(k, b, r.lo - 1, r.hi + 1);
            }
        }
    }
}

// Reaches the free voxels of line (k, b) among [lo, hi] (unwrapped along
// axis 0), each with the whole free run it lies in, and pushes those runs.
void ReachableFloor::push_runs(int k, int b, long lo, long hi) {
    std::uint8_t* line = grid_.data() + (static_cast<std::size_t>(k) * n1_ + b) * n0_;
    const long n = n0_;
    if (wrap0_) {
        if (hi - lo + 1 >= n) lo = 0, hi = n - 1;
    } else {
        lo = std::max(lo, 0L), hi = std::min(hi, n - 1);
    }
    for (long a = lo; a <= hi; ++a) {
        // The next free voxel of the scan, by memchr over the unwrapped part.
        const long i0 = reach_floor::wrap_near(a, n);
        const long len = std::min(hi - a + 1, n - i0);
        const void* hit = std::memchr(line + i0, kFree, static_cast<std::size_t>(len));
        if (!hit) {
            a += len - 1;
            continue;
        }
        const long i = static_cast<const std::uint8_t*>(hit) - line;
        a += i - i0;
        line[i] = kReached;
        long left = i, right = i;  // unwrapped; marking as we go stops a wrap around a free line
        while (true) {
            const long j = left - 1;
            if (!wrap0_ && j < 0) break;
            std::uint8_t& v = line[reach_floor::wrap_near(j, n)];
            if (v != kFree) break;
            v = kReached, left = j;
        }
        while (true) {
            const long j = right + 1;
            if (!wrap0_ && j >= n) break;
            std::uint8_t& v = line[reach_floor::wrap_near(j, n)];
            if (v != kFree) break;
            v = kReached, right = j;
        }
        const long shift = reach_floor::wrap_near(left, n) - left;  // store with lo in [0, n)
        stack_.push_back({k, b, static_cast<int>(left + shift), static_cast<int>(right + shift)});
        lowest_ = std::min(lowest_, k);
    }
}

}  // namespace pourpack::detail
