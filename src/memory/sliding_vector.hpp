// A flat array indexed by absolute position whose front can be forgotten:
// elements [base, end) are kept, those before base were dropped. A streaming
// pour (issue 15) keeps the records of the particles near the surface only,
// yet the engines keep addressing them by particle id, through origin(): a
// pointer p with p[i] the element at absolute index i >= base, so the hot
// loops are those of a plain array. The dropped front is reclaimed by moving
// the kept part down once it is at least as long as the kept part (and a few
// pages): each element moves O(1) times on average, and the storage stays
// within twice the largest kept range, reusing the same pages.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

#include "memory/huge_pages.hpp"

namespace pourpack::detail {

template <class T, class Alloc = HugePageAllocator<T>>
class SlidingVector {
public:
    SlidingVector() = default;
    SlidingVector(const SlidingVector& o) : v_(o.v_), base_(o.base_), dead_(o.dead_) { origin_ = v_.data() - base_; }
    SlidingVector(SlidingVector&& o) noexcept
        : v_(std::move(o.v_)), origin_(o.origin_), base_(o.base_), dead_(o.dead_) {
        o.origin_ = nullptr, o.base_ = o.dead_ = 0;
    }
    SlidingVector& operator=(SlidingVector o) noexcept {
        std::swap(v_, o.v_), std::swap(origin_, o.origin_), std::swap(base_, o.base_), std::swap(dead_, o.dead_);
        return *this;
    }

    /// Absolute size: one past the last index ever added.
    std::size_t size() const noexcept { return base_ + v_.size(); }
    /// The first index still kept.
    std::size_t base() const noexcept { return base_; }
    bool empty() const noexcept { return size() == 0; }

    const T& operator[](std::size_t i) const noexcept {
        assert(i >= base_ && i < size());
        return v_[i - base_];
    }
    T& operator[](std::size_t i) noexcept {
        assert(i >= base_ && i < size());
        return v_[i - base_];
    }
    /// origin()[i] is element i for base() <= i < size(). (The pointer
    /// itself lies before the storage when base() > 0; only indices >=
    /// base() are ever applied to it.)
    /// Kept as a member, so that the hot loops pay one load, as for data().
    const T* origin() const noexcept { return origin_; }
    T* origin() noexcept { return origin_; }

    void push_back(const T& value) {
        v_.push_back(value);
        origin_ = v_.data() - base_;
    }
    /// Grows (or shrinks) to absolute size n, new elements set to value.
    void resize(std::size_t n, const T& value) {
        assert(n >= base_);
        v_.resize(n - base_, value);
        origin_ = v_.data() - base_;
    }
    void reserve(std::size_t n) {
        v_.reserve(n);
        origin_ = v_.data() - base_;
    }
    std::size_t capacity() const noexcept { return v_.capacity(); }

    /// The whole array, moved out, when nothing was ever dropped.
    std::vector<T, Alloc> take() {
        if (base_ != 0 || dead_ != 0) throw std::logic_error("SlidingVector::take after drop_before");
        origin_ = nullptr;
        return std::move(v_);
    }

    /// Forgets the elements before absolute index k (no-op if k <= base).
    void drop_before(std::size_t k) {
        k = std::min(k, size());
        if (k <= base_) return;
        dead_ = k;
        const std::size_t dead = k - base_, live = v_.size() - dead;
        if (dead >= live && dead * sizeof(T) >= kMinMove) {
            v_.erase(v_.begin(), v_.begin() + static_cast<std::ptrdiff_t>(dead));
            base_ = k;
            origin_ = v_.data() - base_;
        }
    }
    /// The first index not dropped (>= base(): dropped elements may still
    /// be stored until they are reclaimed).
    std::size_t kept_from() const noexcept { return std::max(base_, dead_); }

private:
    static constexpr std::size_t kMinMove = std::size_t{1} << 16;
    std::vector<T, Alloc> v_;
    T* origin_ = nullptr;
    std::size_t base_ = 0;
    std::size_t dead_ = 0;
};

}  // namespace pourpack::detail
