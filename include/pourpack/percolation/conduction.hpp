// Conduction through one class of discs, chosen by radius: whether the
// conducting discs alone span the box (every one present, the others
// removed), and their clusters.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/percolation/direction.hpp"
#include "pourpack/percolation/network.hpp"

namespace pourpack {

/// A condition on the radius, for conduction through one class of discs:
/// "r<5", "r<=5", "r>3.5", "r>=3.5", "A<=r<=B" (also "A<r<B" and the mixed
/// forms); blanks are allowed anywhere.
class RadiusCondition {
public:
    /// InputError naming the text when it is not one of the forms, a bound
    /// is not a finite number, or the range is empty.
    static RadiusCondition parse(std::string_view text);

    bool operator()(double r) const noexcept;
    const std::string& text() const noexcept { return text_; }

    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    bool lower_inclusive = false;
    bool upper_inclusive = false;

private:
    std::string text_;
};

/// Conduction through the conducting discs alone (every one of them present,
/// the others removed: p = 1 of the subgraph).
struct Conduction {
    std::size_t discs = 0;       ///< all discs
    std::size_t conducting = 0;  ///< discs that conduct
    double fraction = 0.0;       ///< conducting / discs
    /// Indexed by SpanDirection: whether a cluster of conducting discs spans
    /// (joins the two walls, or wraps around a periodic axis), and the size
    /// (discs) of the largest spanning cluster (0 if none).
    std::array<bool, kSpanDirections> spans{};
    std::array<std::size_t, kSpanDirections> spanning_cluster{};
    std::size_t largest_cluster = 0;  ///< largest conducting cluster, spanning or not
    std::size_t clusters = 0;         ///< number of conducting clusters
};
/// `geometry`, of the whole graph's discs, is needed only to detect wrapping
/// around periodic axes (without it a periodic side axis never spans).
Conduction conduction(const ContactGraph& graph, const std::vector<bool>& conducting,
                      const NetworkGeometry& geometry = {});

}  // namespace pourpack
