// Bond-orientational order (bond_order.hpp) on hand-checked lattices: psi6
// of discs (hexagonal patch 1, square lattice 0), Steinhardt Q6 of spheres
// (fcc 0.5745, simple cubic 0.3536), periodic bonds by the minimum image.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "pourpack/bond_order.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/error.hpp"

using namespace pourpack;

namespace {

constexpr double kEps = 1e-9;

ContactGraph contacts(const Packing& p) { return ContactGraph::build(p, kEps); }

}  // namespace

TEST(BondOrder, HexagonalPatchHasPsi6One) {
    // A triangular lattice of unit discs, spacing 2, rotated by 0.3 rad:
    // every bond angle is 0.3 rad plus a multiple of 60 deg, so every disc,
    // inside (6 contacts) or on the rim (2 to 5), has psi6 = 1 (the modulus
    // ignores the rotation). psi3 tells bonds 60 deg apart from each other:
    // below 1 for a disc with six.
    Packing p;
    p.box = Container{60.0, 60.0};
    const double c = std::cos(0.3), s = std::sin(0.3);
    for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 7; ++col) {
            const double u = 2.0 * col + (row % 2 ? 1.0 : 0.0), v = std::sqrt(3.0) * row;
            p.push_back(30.0 + c * (u - 7.0) - s * (v - 5.0), 30.0 + s * (u - 7.0) + c * (v - 5.0), 1.0);
        }
    const ContactGraph g = contacts(p);
    BondOrder b, b3(3);
    b.compute(p, g);
    b3.compute(p, g);
    std::size_t six = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_GE(b.neighbours()[i], 2u) << i;
        EXPECT_NEAR(b.values()[i], 1.0, 1e-12) << i;
        if (b.neighbours()[i] == 6) {
            EXPECT_NEAR(b3.values()[i], 0.0, 1e-12) << i;  // exp(3 i k 60 deg) = +-1, three of each
            ++six;
        }
    }
    EXPECT_EQ(six, 25u);  // the 5 x 5 inside
    EXPECT_NEAR(b.mean(), 1.0, 1e-12);
}

TEST(BondOrder, SquareLatticeHasPsi6ZeroAndALoneDiscZero) {
    // Four bonds at 0, 90, 180, 270 deg: exp(6 i theta) = 1, -1, 1, -1.
    Packing p;
    p.box = Container{40.0, 40.0};
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) p.push_back(10.0 + 2.0 * i, 10.0 + 2.0 * j, 1.0);
    p.push_back(35.0, 35.0, 1.0);  // no contact
    BondOrder b;
    b.compute(p, contacts(p));
    std::size_t four = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
        if (b.neighbours()[i] == 4) {
            EXPECT_NEAR(b.values()[i], 0.0, 1e-12) << i;
            ++four;
        }
    EXPECT_EQ(four, 9u);
    // A corner disc: bonds at 0 and 90 deg, (1 - 1) / 2 = 0; an edge disc,
    // bonds at 0, 90, 180 deg: (1 - 1 + 1) / 3.
    EXPECT_NEAR(b.values()[0], 0.0, 1e-12);
    EXPECT_NEAR(b.values()[1], 1.0 / 3.0, 1e-12);
    EXPECT_EQ(b.neighbours().back(), 0u);
    EXPECT_EQ(b.values().back(), 0.0);
    // The means: all particles, and the inside ones only.
    std::vector<std::uint8_t> inside(p.size(), 0);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) inside[i] = b.neighbours()[i] == 4;
    EXPECT_NEAR(b.mean(inside), 0.0, 1e-12);
    double sum = 0.0;
    for (double v : b.values()) sum += v;
    EXPECT_DOUBLE_EQ(b.mean(), sum / static_cast<double>(p.size()));
    EXPECT_TRUE(std::isnan(b.mean(std::vector<std::uint8_t>(p.size(), 0))));
}

TEST(BondOrder, PeriodicBondsTakeTheMinimumImage) {
    // A at x = 0.5 touches C at angle 0 and B across the periodic side at
    // angle 120 deg (displacement (-1, sqrt 3)): psi6 = |1 + exp(i 720 deg)| / 2
    // = 1. Without the minimum image, B would sit at about 5 deg.
    Packing p;
    p.box = Container{20.0, 20.0};
    p.box.periodic = true;
    p.push_back(0.5, 1.0, 1.0);                         // A
    p.push_back(2.5, 1.0, 1.0);                         // C
    p.push_back(20.0 - 0.5, 1.0 + std::sqrt(3.0), 1.0);  // B
    const ContactGraph g = contacts(p);
    BondOrder b;
    b.compute(p, g);
    ASSERT_EQ(b.neighbours()[0], 2u);
    EXPECT_NEAR(b.values()[0], 1.0, 1e-12);
}

namespace {

/// A sphere at the centre of a box and its neighbours at distance 2 along
/// the unit directions `dirs` (all unit spheres).
Packing star(const std::vector<std::array<double, 3>>& dirs) {
    Packing p;
    p.box = Container{20.0, 20.0, 20.0, 3};
    p.push_back(10.0, 10.0, 10.0, 1.0);
    for (const auto& d : dirs) {
        const double n = std::hypot(d[0], d[1], d[2]);
        p.push_back(10.0 + 2.0 * d[0] / n, 10.0 + 2.0 * d[1] / n, 10.0 + 2.0 * d[2] / n, 1.0);
    }
    return p;
}

double centre_q(const Packing& p, int l = 6) {
    BondOrder b(l);
    b.compute(p, contacts(p));
    EXPECT_EQ(b.neighbours()[0], p.size() - 1);
    return b.values()[0];
}

}  // namespace

TEST(BondOrder, SteinhardtQ6OfFccAndSimpleCubic) {
    std::vector<std::array<double, 3>> fcc;
    for (int a = -1; a <= 1; a += 2)
        for (int b = -1; b <= 1; b += 2) {
            fcc.push_back({double(a), double(b), 0.0});
            fcc.push_back({double(a), 0.0, double(b)});
            fcc.push_back({0.0, double(a), double(b)});
        }
    ASSERT_EQ(fcc.size(), 12u);
    EXPECT_NEAR(centre_q(star(fcc)), 0.57452, 5e-5);
    const std::vector<std::array<double, 3>> sc = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    EXPECT_NEAR(centre_q(star(sc)), 1.0 / std::sqrt(8.0), 1e-12);  // 0.35355
    // Q4 of simple cubic (Steinhardt et al. 1983): 0.76376; of fcc 0.19094.
    EXPECT_NEAR(centre_q(star(sc), 4), 0.76376, 5e-5);
    EXPECT_NEAR(centre_q(star(fcc), 4), 0.19094, 5e-5);
    // A sphere with one bond has q_l = 1 (its own direction); a lone one 0.
    EXPECT_NEAR(centre_q(star({{0.3, -0.2, 0.9}})), 1.0, 1e-12);
    EXPECT_THROW(BondOrder(0), InputError);
}

// ---------------------------------------------------------------- in analyze

#include <nlohmann/json.hpp>

#include "pourpack/analysis.hpp"
#include "pourpack/analysis_json.hpp"

namespace {

/// A simple cubic block of side x side x side touching unit spheres filling
/// its box (2 side wide) from the corner.
Packing cubic_block(int side) {
    Packing sc;
    sc.box = Container{2.0 * side, 2.0 * side, 2.0 * side, 3};
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k) sc.push_back(1.0 + 2.0 * i, 1.0 + 2.0 * j, 1.0 + 2.0 * k, 1.0);
    return sc;
}

AnalysisResult analyse(const Packing& p, bool bond_order = true) {
    AnalysisOptions o;
    o.bond_order = bond_order;
    PackingAnalysis a(o);
    a.compute(p, contacts(p));
    return a.result();
}

}  // namespace

TEST(BondOrderAnalysis, InteriorMeanOfLatticesInAnalysisJson) {
    // A hexagonal pile of unit discs on the floor of a 40-wide box: every
    // bond is a lattice direction, so the interior mean of psi6 is 1.
    Packing hex;
    hex.box = Container{40.0, 30.0};
    for (int row = 0; row < 14; ++row)
        for (double x = row % 2 ? 2.0 : 1.0; x <= 39.0; x += 2.0) hex.push_back(x, 1.0 + std::sqrt(3.0) * row, 1.0);
    const AnalysisResult h = analyse(hex);
    ASSERT_GT(h.interior_n, 50u);
    EXPECT_NEAR(h.bond_order_mean, 1.0, 1e-12);
    const auto jh = nlohmann::json::parse(analysis_json(h));
    EXPECT_NEAR(jh["psi6_mean"].get<double>(), 1.0, 1e-12);
    EXPECT_FALSE(jh.contains("q6_mean"));
    // A square pile: every interior disc has its 4 contacts, psi6 = 0.
    Packing square;
    square.box = Container{30.0, 30.0};
    for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j) square.push_back(1.0 + 2.0 * i, 1.0 + 2.0 * j, 1.0);
    const AnalysisResult s = analyse(square);
    ASSERT_GT(s.interior_n, 20u);
    EXPECT_NEAR(s.bond_order_mean, 0.0, 1e-12);
    // Off: NaN, written as null.
    const AnalysisResult off = analyse(square, false);
    EXPECT_TRUE(std::isnan(off.bond_order_mean));
    EXPECT_TRUE(nlohmann::json::parse(analysis_json(off))["psi6_mean"].is_null());
    // A simple cubic pile of unit spheres: Q6 = 1 / sqrt 8 inside.
    const Packing sc = cubic_block(8);
    const AnalysisResult c = analyse(sc);
    ASSERT_GT(c.interior_n, 0u);
    EXPECT_NEAR(c.bond_order_mean, 1.0 / std::sqrt(8.0), 1e-12);
    const auto jc = nlohmann::json::parse(analysis_json(c));
    EXPECT_NEAR(jc["q6_mean"].get<double>(), 1.0 / std::sqrt(8.0), 1e-12);
    EXPECT_FALSE(jc.contains("psi6_mean"));
}

// ------------------------------------------------------ render --color psi6

#include "decoded_png.hpp"
#include "pourpack/render/colour.hpp"
#include "pourpack/render/image.hpp"
#include "pourpack/render/spheres.hpp"

TEST(BondOrderRender, DiscsAreColouredByPsi6OnTheDecodedPixels) {
    // A hexagonal patch (left) and a square patch (right) of unit discs: each
    // hexagonal disc has |psi6| = 1, the top colour of the map; each square
    // disc with its 4 contacts has 0, the bottom colour; the corner and edge
    // discs of the square patch 0 and 1/3.
    Packing p;
    p.box = Container{60.0, 24.0};
    std::vector<std::size_t> hex, square_inside;
    for (int row = 0; row < 8; ++row)
        for (int col = 0; col < 8; ++col) {
            hex.push_back(p.size());
            p.push_back(3.0 + 2.0 * col + (row % 2), 3.0 + std::sqrt(3.0) * row, 1.0);
        }
    for (int row = 0; row < 8; ++row)
        for (int col = 0; col < 8; ++col) {
            if (row > 0 && row < 7 && col > 0 && col < 7) square_inside.push_back(p.size());
            p.push_back(36.0 + 2.0 * col, 3.0 + 2.0 * row, 1.0);
        }
    const ContactGraph g = contacts(p);
    render::RenderOptions o;
    o.coloring = render::Coloring::Psi6;
    o.scale = 12.0;
    const render::ImageLayout l = render::image_layout(p, o);
    EXPECT_GT(l.legend_height, 0);  // the colour bar
    const pourpack::testing::DecodedPng png(render::render_image(p, g, o, render::ImageFormat::Png));
    ASSERT_TRUE(png.ok());
    const render::Colour one = render::colour_map(1.0), zero = render::colour_map(0.0);
    ASSERT_NE(one, zero);
    for (const std::size_t i : hex) EXPECT_EQ(png.at(l.px(p.x[i]), l.py(p.y[i])), one) << i;
    for (const std::size_t i : square_inside) EXPECT_EQ(png.at(l.px(p.x[i]), l.py(p.y[i])), zero) << i;
    const std::size_t edge = 64 + 1;  // row 0, col 1 of the square patch: bonds at 0, 90, 180 deg
    EXPECT_EQ(png.at(l.px(p.x[edge]), l.py(p.y[edge])), render::colour_map(1.0 / 3.0));
    // The legend's bar, below the box, runs from the bottom colour of the map
    // to the top one (drawn as a gradient: within a few levels of each).
    const auto near = [](render::Colour a, render::Colour b) {
        for (int shift : {16, 8, 0})
            if (std::abs(static_cast<int>((a >> shift) & 0xFF) - static_cast<int>((b >> shift) & 0xFF)) > 12) return false;
        return true;
    };
    std::size_t top_below = 0, bottom_below = 0;
    const int y_box = static_cast<int>(l.py(0.0) + l.margin);
    for (int y = y_box; y < png.height(); ++y)
        for (int x = 0; x < png.width(); ++x) {
            top_below += near(png.at(x, y), one);
            bottom_below += near(png.at(x, y), zero);
        }
    EXPECT_GT(top_below, 0u);
    EXPECT_GT(bottom_below, 0u);
    // The colours are disc_colours' (the same code draws frames).
    const std::vector<render::Colour> c = render::disc_colours(p, g, render::Coloring::Psi6);
    EXPECT_EQ(c[hex[20]], one);
    EXPECT_EQ(render::parse_coloring("psi6"), render::Coloring::Psi6);
    EXPECT_STREQ(render::coloring_name(render::Coloring::Psi6), "psi6");
}

TEST(BondOrderRender, SpheresAreColouredByTheirLocalQ6OnABarTo0Point6) {
    // A simple cubic block: an inside sphere has q6 = 1 / sqrt 8 = 0.354,
    // drawn at 0.354 / 0.6 of the map; the picture renders with its bar.
    const Packing sc = cubic_block(5);
    const ContactGraph g = contacts(sc);
    const std::vector<render::Colour> c = render::disc_colours(sc, g, render::Coloring::Psi6);
    const std::size_t inside = (2 * 5 + 2) * 5 + 2;
    EXPECT_EQ(c[inside], render::colour_map(1.0 / std::sqrt(8.0) / 0.6));
    // A corner sphere (3 orthogonal bonds) has the inside's q6 (q6 does not
    // see inversion); an edge one (bonds +-x, +y, +z) has another.
    EXPECT_EQ(c[0], c[inside]);
    EXPECT_NE(c[(2 * 5 + 0) * 5 + 0], c[inside]);
    render::RenderOptions o;
    o.coloring = render::Coloring::Psi6;
    const pourpack::testing::DecodedPng png(
        render::render_spheres(sc, &g, o, render::SphereView{}, render::ImageFormat::Png));
    EXPECT_TRUE(png.ok());
    // Without contacts there is no bond order to colour by.
    EXPECT_THROW(render::render_spheres(sc, nullptr, o, render::SphereView{}, render::ImageFormat::Png), InputError);
}
