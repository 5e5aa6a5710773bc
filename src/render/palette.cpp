// The colours of pourpack's pictures: one continuous map (radius, order), one
// diverging palette for coordination, one qualitative palette for clusters.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/render/colour.hpp"

namespace pourpack::render {

namespace {

// Nine evenly spaced samples of matplotlib's viridis (perceptually uniform,
// readable in grey and by colour-blind readers); linear in between.
constexpr std::array<Colour, 9> kViridis{0x440154, 0x482878, 0x3E4989, 0x31688E, 0x26828E,
                                         0x1F9E89, 0x35B779, 0x6ECE58, 0xFDE725};

// ColorBrewer RdYlBu, centred on f = 4 (the isostatic coordination of
// frictionless discs): blue below, yellow at 4, red above; grey for 0.
constexpr std::array<Colour, 9> kCoordination{0x8C8C8C, 0x313695, 0x4575B4, 0x91BFDB, 0xFEE090,
                                              0xFC8D59, 0xD73027, 0xA50026, 0x67001F};

// Tableau 10 without its grey, which marks isolated discs.
constexpr std::array<Colour, 9> kClusters{0x4E79A7, 0xF28E2B, 0xE15759, 0x76B7B2, 0x59A14F,
                                          0xEDC948, 0xB07AA1, 0xFF9DA7, 0x9C755F};
constexpr Colour kIsolated = 0xBAB0AC;

int channel(Colour c, int shift) { return static_cast<int>((c >> shift) & 0xFF); }

}  // namespace

Coloring parse_coloring(std::string_view name) {
    if (name == "none") return Coloring::None;
    if (name == "radius") return Coloring::Radius;
    if (name == "coordination") return Coloring::Coordination;
    if (name == "order") return Coloring::Order;
    if (name == "cluster") return Coloring::Cluster;
    if (name == "psi6") return Coloring::Psi6;
    throw InputError("--color: '" + std::string(name) + "' is not one of none|radius|coordination|order|cluster|psi6");
}

const char* coloring_name(Coloring c) noexcept {
    switch (c) {
        case Coloring::None: return "none";
        case Coloring::Radius: return "radius";
        case Coloring::Coordination: return "coordination";
        case Coloring::Order: return "order";
        case Coloring::Cluster: return "cluster";
        case Coloring::Psi6: return "psi6";
    }
    return "?";
}

Colour colour_map(double t) noexcept {
    if (!(t > 0.0)) t = 0.0;  // NaN too
    if (t > 1.0) t = 1.0;
    // Quantised to 256 levels, so that a picture holds at most 256 colours
    // from the map (the PNG painter fills each colour in one batch).
    const double level = std::round(t * 255.0) / 255.0;
    const double pos = level * static_cast<double>(kViridis.size() - 1);
    const auto k = std::min<std::size_t>(kViridis.size() - 2, static_cast<std::size_t>(pos));
    const double w = pos - static_cast<double>(k);
    Colour out = 0;
    for (int shift : {16, 8, 0}) {
        const double v = (1.0 - w) * channel(kViridis[k], shift) + w * channel(kViridis[k + 1], shift);
        out |= static_cast<Colour>(std::lround(v)) << shift;
    }
    return out;
}

Colour coordination_colour(std::uint32_t f) noexcept {
    return kCoordination[std::min<std::size_t>(f, kCoordination.size() - 1)];
}

Colour cluster_colour(std::uint32_t rank, std::size_t size) noexcept {
    if (size <= 1) return kIsolated;
    return kClusters[rank % kClusters.size()];
}

}  // namespace pourpack::render
