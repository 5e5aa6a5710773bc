// Pictures of 3D packings (render/spheres.hpp): the perspective view (not
// blank, shaded, nearer spheres over farther ones, fast on many spheres) and
// slices (the cut circles' area and count, colours by height), the --slice
// and --color parsers, and the errors; the contact network and the recorded
// paths on both (decoded pixels red where a segment or a path passes, not
// without them; slices draw only the contacts of cut spheres).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <tuple>

#include "decoded_png.hpp"
#include "deposition/sphere_engine.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/render.hpp"
#include "render/sphere_camera.hpp"
#include "render/sphere_paint.hpp"
#include "render/sphere_scene.hpp"
#include "test_support.hpp"

using namespace pourpack;
using namespace pourpack::render;
using Png = pourpack::testing::DecodedPng;
namespace rd = pourpack::render::detail;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Packing empty_box(double L, double W, double H) {
    Packing p;
    p.box = Container{L, H, W, 3};
    return p;
}

/// A poured pile: `count` spheres of radius 1 (or uniform on 0.7..1.3) in an
/// L x L open box.
const Packing& pile(std::uint64_t count = 600, double L = 14.0, bool poly = false) {
    static std::map<std::tuple<std::uint64_t, double, bool>, Packing> cache;
    const auto key = std::make_tuple(count, L, poly);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    DepositionOptions o;
    o.box = Container{L, kInf, L, 3};
    o.count = count;
    o.seed = 3;
    o.radii = poly ? RadiusDistribution::uniform(0.7, 1.3) : RadiusDistribution::mono(1.0);
    const pourpack::detail::SpherePour s = pourpack::detail::pour_spheres(o);
    Packing p = empty_box(L, L, kInf);
    for (std::size_t i = 0; i < s.x.size(); ++i) p.push_back(s.x[i], s.y[i], s.z[i], s.r[i]);
    return cache.emplace(key, std::move(p)).first->second;
}

double colour_distance(Colour a, Colour b) {
    double d = 0.0;
    for (int shift : {0, 8, 16}) {
        const double u = (a >> shift) & 0xFF, v = (b >> shift) & 0xFF;
        d += (u - v) * (u - v);
    }
    return std::sqrt(d);
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
    return n;
}

template <class F>
void expect_input_error(F&& f, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "no InputError (expected one naming '" << needle << "')";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

}  // namespace

// ------------------------------------------------------------ perspective

TEST(SpherePerspective, PictureIsNotBlankAndShaded) {
    const Packing& p = pile();
    RenderOptions o;
    o.coloring = Coloring::Radius;
    const std::string png = render_spheres(p, nullptr, o, SphereView{}, ImageFormat::Png);
    const Png img(png);
    ASSERT_TRUE(img.ok());
    // The longer side of the drawing is 1024 px, plus the margins (and the legend band below).
    EXPECT_EQ(std::max(img.width(), img.height() - 64), 1056);
    EXPECT_GT(std::min(img.width(), img.height()), 300);
    std::size_t coloured = 0;
    std::set<Colour> colours;
    for (int y = 0; y < img.height(); y += 2)
        for (int x = 0; x < img.width(); x += 2) {
            const Colour c = img.at(x, y);
            if (c != kBackground) ++coloured;
            colours.insert(c);
        }
    EXPECT_GT(coloured, static_cast<std::size_t>(img.width() * img.height() / 4 / 5));  // a fifth at least
    EXPECT_GT(colours.size(), 200u);  // shading, not flat fills
}

TEST(SpherePerspective, NearerSphereCoversFartherOne) {
    // Two spheres on one line of sight; whichever is listed first, the
    // nearer one's colour shows at its projected centre.
    Packing base = empty_box(20.0, 20.0, 20.0);
    RenderOptions o;
    o.coloring = Coloring::Order;  // sphere 1: colour_map(0), sphere 2: colour_map(1)
    o.legend = false;
    const auto layout = rd::perspective_layout(base, o, SphereView{}.elevation, false);
    const rd::Vec3 near_c{10.0, 10.0, 8.0};
    const rd::Vec3 towards_eye = pourpack::detail::normalized(layout.camera.eye - near_c);
    const rd::Vec3 far_c = near_c - 4.0 * towards_eye;
    double px = 0.0, py = 0.0;
    layout.camera.project(near_c, px, py);
    for (bool near_first : {true, false}) {
        Packing p = base;
        const rd::Vec3 a = near_first ? near_c : far_c, b = near_first ? far_c : near_c;
        p.push_back(a.x, a.y, a.z, 1.5);
        p.push_back(b.x, b.y, b.z, 1.5);
        const Png img(render_spheres(p, nullptr, o, SphereView{}, ImageFormat::Png));
        ASSERT_TRUE(img.ok());
        const Colour near_colour = colour_map(near_first ? 0.0 : 1.0), far_colour = colour_map(near_first ? 1.0 : 0.0);
        const Colour at = img.at(px, py);
        EXPECT_LT(colour_distance(at, rd::shade_sphere(near_colour, 0.0, 0.0)), 12.0) << std::hex << at;
        EXPECT_GT(colour_distance(at, rd::shade_sphere(far_colour, 0.0, 0.0)), 100.0) << std::hex << at;
    }
}

TEST(SpherePerspective, HiddenSpheresAreCulledWithoutChangingThePicture) {
    const Packing& p = pile();
    RenderOptions o;
    o.coloring = Coloring::Order;
    const auto layout = rd::perspective_layout(p, o, SphereView{}.elevation, true);
    std::vector<std::pair<double, rd::SphereSprite>> by_depth;
    for (std::size_t i = 0; i < p.size(); ++i) {
        rd::SphereSprite s{};
        const rd::Vec3 c{p.x[i], p.y[i], p.z[i]};
        layout.camera.project(c, s.cx, s.cy);
        s.r = layout.camera.focal * p.r[i] / layout.camera.depth(c);
        by_depth.emplace_back(layout.camera.depth(c), s);
    }
    std::sort(by_depth.begin(), by_depth.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<rd::SphereSprite> all;
    for (const auto& e : by_depth) all.push_back(e.second);
    for (std::size_t k = 0; k < all.size(); ++k) all[k].colour = colour_map(k / double(all.size()));
    std::vector<rd::SphereSprite> kept = all;
    rd::cull_hidden(kept, layout.width, layout.height, 1.0);
    EXPECT_LT(kept.size(), all.size() * 9 / 10);  // a pile hides spheres
    EXPECT_GT(kept.size(), all.size() / 10);
    // Painting all of them or only those kept gives the same pixels.
    auto paint = [&](const std::vector<rd::SphereSprite>& sprites) {
        cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, layout.width, layout.height);
        cairo_t* cr = cairo_create(s);
        cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
        cairo_paint(cr);
        cairo_destroy(cr);
        rd::raster_spheres(s, sprites, 1.0, rd::DeviceMap{});
        cairo_surface_flush(s);
        const auto* data = reinterpret_cast<const char*>(cairo_image_surface_get_data(s));
        std::string bytes(data, static_cast<std::size_t>(cairo_image_surface_get_stride(s)) * layout.height);
        cairo_surface_destroy(s);
        return bytes;
    };
    EXPECT_TRUE(paint(all) == paint(kept));
}

TEST(SpherePerspective, VectorFormatsAndFile) {
    const Packing& p = pile(200, 10.0, true);
    RenderOptions o;
    o.coloring = Coloring::Radius;
    const std::string pdf = render_spheres(p, nullptr, o, SphereView{}, ImageFormat::Pdf);
    EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
    const std::string svg = render_spheres(p, nullptr, o, SphereView{}, ImageFormat::Svg);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("radialGradient"), std::string::npos);
    const auto path = pourpack::testing::scratch("render_spheres", "pile.png");
    write_spheres(p, nullptr, o, SphereView{}, path.string());
    EXPECT_TRUE(Png(pourpack::testing::slurp(path)).ok());
    expect_input_error([&] { write_spheres(p, nullptr, o, SphereView{}, (path.parent_path() / "x.jpg").string()); },
                       "x.jpg");
}

TEST(SpherePerspective, SizeOptions) {
    const Packing& p = pile();
    RenderOptions o;
    o.width_px = 600;
    const Png img(render_spheres(p, nullptr, o, SphereView{}, ImageFormat::Png));
    EXPECT_EQ(img.width(), 600);
    const PictureSize size = sphere_picture_size(p, o, SphereView{});
    EXPECT_EQ(size.width, img.width());
    EXPECT_EQ(size.height, img.height());
    o.coloring = Coloring::Radius;
    const Png slice(render_spheres(p, nullptr, o, parse_slice("x=3"), ImageFormat::Png));
    EXPECT_EQ(sphere_picture_size(p, o, parse_slice("x=3")).height, slice.height());
    expect_input_error([&] { sphere_picture_size(p, o, parse_slice("y=99")); }, "y=99");
    RenderOptions tall;
    tall.scale = 3.0;
    const auto l = rd::perspective_layout(p, tall, 38.0, false);
    const double centre = l.camera.depth({7.0, 7.0, l.box_height / 2.0});
    EXPECT_NEAR(l.camera.focal / centre, 3.0, 0.3);  // about 3 px per unit at the box centre
}

TEST(SpherePerspective, ManySpheresStayFast) {
    // 2 * 10^5 spheres on a cubic lattice (no deposition needed): one sort,
    // hidden ones culled, the rest painted.
    const int side = 60, layers = 56;
    Packing p = empty_box(side, side, kInf);
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) p.push_back(i + 0.5, j + 0.5, k + 0.5, 0.5);
    RenderOptions o;
    const SphereView view;
    const auto start = std::chrono::steady_clock::now();
    const std::string png = render_spheres(p, nullptr, o, view, ImageFormat::Png);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(Png(png).ok());
    RecordProperty("seconds", std::to_string(seconds));
    // About 0.2 s in a Release build; the time is recorded, not asserted
    // (an accidental quadratic would hit ctest's timeout).
}

// ------------------------------------------------------------------ slices

TEST(SphereSlice, CutCircleHasTheRightArea) {
    // One sphere R = 10 at height 15, cut at z = 21: a circle of radius 8 at
    // (20, 20) of the 40 x 40 plane, 96 px at 12 px per unit.
    Packing p = empty_box(40.0, 40.0, 30.0);
    p.push_back(20.0, 20.0, 15.0, 10.0);
    RenderOptions o;
    o.scale = 12.0;
    o.legend = false;
    const Png img(render_spheres(p, nullptr, o, parse_slice("z=21"), ImageFormat::Png));
    ASSERT_TRUE(img.ok());
    const double m = 16.0 * std::max(1.0, 12.0 * 40.0 / 1024.0);
    EXPECT_EQ(img.width(), static_cast<int>(std::lround(40.0 * 12.0 + 2.0 * m)));
    // Pixels at least half covered by the plain fill, inside the box.
    const double ink = 255.0 - ((kPlainDisc >> 8) & 0xFF);
    std::size_t covered = 0;
    for (int y = static_cast<int>(m); y < static_cast<int>(m + 480.0); ++y)
        for (int x = static_cast<int>(m); x < static_cast<int>(m + 480.0); ++x)
            if (255.0 - ((img.at(x, y) >> 8) & 0xFF) > 0.5 * ink) ++covered;
    const double expected = std::numbers::pi * (100.0 - 36.0) * 144.0;
    EXPECT_NEAR(covered / expected, 1.0, 0.025) << covered << " px, expected " << expected;
    RecordProperty("area_ratio", std::to_string(covered / expected));
    EXPECT_EQ(img.at(m + 240.0, m + 240.0), kPlainDisc);  // the centre has the disc's colour
}

TEST(SphereSlice, AllThreeAxesCutWhereTheyShould) {
    Packing p = empty_box(40.0, 30.0, 20.0);
    p.push_back(10.0, 12.0, 5.0, 4.0);
    RenderOptions o;
    o.scale = 10.0;
    o.legend = false;
    const double m = 16.0;
    // x = 10: plane (y, z), the circle at (12, 5) of a 30 x 20 picture.
    const Png x(render_spheres(p, nullptr, o, parse_slice("x=10"), ImageFormat::Png));
    EXPECT_EQ(x.width(), 300 + 32);
    EXPECT_EQ(x.height(), 200 + 32);
    EXPECT_EQ(x.at(m + 120.0, m + 150.0), kPlainDisc);
    // y = 12: plane (x, z).
    const Png y(render_spheres(p, nullptr, o, parse_slice("y=12"), ImageFormat::Png));
    EXPECT_EQ(y.width(), 400 + 32);
    EXPECT_EQ(y.at(m + 100.0, m + 150.0), kPlainDisc);
    // z = 5: plane (x, y), the L x W rectangle.
    const Png z(render_spheres(p, nullptr, o, parse_slice("z=5"), ImageFormat::Png));
    EXPECT_EQ(z.height(), 300 + 32);
    EXPECT_EQ(z.at(m + 100.0, m + 300.0 - 120.0), kPlainDisc);
    // A plane that misses the sphere: nothing but background inside the box.
    const Png miss(render_spheres(p, nullptr, o, parse_slice("z=10"), ImageFormat::Png));
    EXPECT_EQ(miss.at(m + 100.0, m + 180.0), kBackground);
}

TEST(SphereSlice, SvgHasOneCirclePerCutSphere) {
    const Packing& p = pile();
    RenderOptions o;
    o.coloring = Coloring::Radius;
    for (double at : {1.0, 2.7, 4.0}) {
        std::size_t cut = 0;
        for (std::size_t i = 0; i < p.size(); ++i) cut += std::abs(p.z[i] - at) < p.r[i] ? 1 : 0;
        ASSERT_GT(cut, 10u);
        SphereView v;
        v.kind = SphereView::Kind::Slice;
        v.slice_axis = 2;
        v.slice_at = at;
        const std::string svg = render_spheres(p, nullptr, o, v, ImageFormat::Svg);
        EXPECT_EQ(count(svg, "<circle"), cut) << "z = " << at;
        EXPECT_EQ(count(svg, "<line class=\"wall\""), 4u);  // the z slice's rectangle is closed
    }
    // An x slice of the open box: floor and sides, no lid.
    const std::string side = render_spheres(p, nullptr, o, parse_slice("x=7"), ImageFormat::Svg);
    EXPECT_EQ(count(side, "<line class=\"wall\""), 3u);
}

TEST(SphereSlice, APeriodicBoxDrawsTheCirclesAcrossASeamOnBothSides) {
    Packing p;
    p.box = Container{10, 10, 8, 3, true};
    p.push_back(5, 4, 1, 1);      // inside: one circle
    p.push_back(0.5, 4, 1, 1);    // across x = 0: and its image at x = 10.5
    p.push_back(9.6, 7.5, 1, 1);  // across x = L and y = W: four copies
    RenderOptions o;
    const std::string svg = render_spheres(p, nullptr, o, parse_slice("z=1"), ImageFormat::Svg);
    EXPECT_EQ(count(svg, "<circle"), 1u + 2u + 4u);
    p.box.periodic = false;
    const std::string walled = render_spheres(p, nullptr, o, parse_slice("z=1"), ImageFormat::Svg);
    EXPECT_EQ(count(walled, "<circle"), 3u);
    // A vertical slice wraps only across (y for x=...), never up.
    p.box.periodic = true;
    const std::string side = render_spheres(p, nullptr, o, parse_slice("y=7.5"), ImageFormat::Svg);
    EXPECT_EQ(count(side, "<circle"), 2u);  // the third sphere and its image across x
}

TEST(SphereSlice, HeightColouringDiffersBetweenBottomAndTop) {
    Packing p = empty_box(20.0, 20.0, 40.0);
    p.push_back(10.0, 10.0, 2.0, 2.0);   // on the floor
    p.push_back(10.0, 10.0, 30.0, 2.0);  // up high
    RenderOptions o;
    o.scale = 10.0;
    SphereView v = parse_slice("y=10");
    parse_sphere_coloring("height", o, v);
    EXPECT_TRUE(v.by_height);
    const Png img(render_spheres(p, nullptr, o, v, ImageFormat::Png));
    ASSERT_TRUE(img.ok());
    const double m = 16.0;
    const Colour bottom = img.at(m + 100.0, m + 400.0 - 20.0), top = img.at(m + 100.0, m + 400.0 - 300.0);
    EXPECT_EQ(bottom, colour_map(0.0));
    EXPECT_EQ(top, colour_map(1.0));
    // The same in the perspective view: the lower sphere's centre pixel is
    // the shaded low end of the map.
    SphereView persp;
    persp.by_height = true;
    const auto l = rd::perspective_layout(p, o, persp.elevation, true);
    double bx, by, tx, ty;
    l.camera.project({10.0, 10.0, 2.0}, bx, by);
    l.camera.project({10.0, 10.0, 30.0}, tx, ty);
    const Png view(render_spheres(p, nullptr, o, persp, ImageFormat::Png));
    EXPECT_LT(colour_distance(view.at(bx, by), rd::shade_sphere(colour_map(0.0), 0.0, 0.0)), 12.0);
    EXPECT_LT(colour_distance(view.at(tx, ty), rd::shade_sphere(colour_map(1.0), 0.0, 0.0)), 12.0);
    // The legend names the height.
    const std::string svg = render_spheres(p, nullptr, o, v, ImageFormat::Svg);
    EXPECT_NE(svg.find(">height z</text>"), std::string::npos);
}

TEST(SphereSlice, CoordinationColoursFromTheContacts) {
    const Packing& p = pile();
    const ContactGraph g = ContactGraph::build(p, 1e-6);
    RenderOptions o;
    o.coloring = Coloring::Coordination;
    const std::string svg = render_spheres(p, &g, o, parse_slice("z=3"), ImageFormat::Svg);
    EXPECT_NE(svg.find("contacts per sphere"), std::string::npos);
    EXPECT_TRUE(Png(render_spheres(p, &g, o, SphereView{}, ImageFormat::Png)).ok());
    expect_input_error([&] { render_spheres(p, nullptr, o, SphereView{}, ImageFormat::Png); }, "contacts");
}

// ------------------------------------------------------- parsing and errors

TEST(SphereParse, SliceSpec) {
    SphereView v = parse_slice("z=3.5");
    EXPECT_EQ(v.kind, SphereView::Kind::Slice);
    EXPECT_EQ(v.slice_axis, 2);
    EXPECT_EQ(v.slice_at, 3.5);
    v = parse_slice(" x = 10 ");
    EXPECT_EQ(v.slice_axis, 0);
    EXPECT_EQ(v.slice_at, 10.0);
    EXPECT_EQ(parse_slice("y=-0.25").slice_axis, 1);
    for (const char* bad : {"w=3", "z=abc", "z=", "3.5", "z=inf", "z=1e999", "z=3.5x", "=2"})
        expect_input_error([&] { parse_slice(bad); }, std::string("'") + bad + "'");
}

TEST(SphereParse, Coloring) {
    RenderOptions o;
    SphereView v;
    parse_sphere_coloring("coordination", o, v);
    EXPECT_EQ(o.coloring, Coloring::Coordination);
    EXPECT_FALSE(v.by_height);
    parse_sphere_coloring("height", o, v);
    EXPECT_TRUE(v.by_height);
    expect_input_error([&] { parse_sphere_coloring("depth", o, v); }, "'depth'");
    expect_input_error([&] { parse_sphere_coloring("depth", o, v); }, "height");
}

TEST(SphereErrors, EmptyBoxIsDrawn) {
    const Packing open = empty_box(10.0, 8.0, kInf), closed = empty_box(10.0, 8.0, 5.0);
    RenderOptions o;
    o.coloring = Coloring::Radius;
    for (const Packing* p : {&open, &closed}) {
        EXPECT_TRUE(Png(render_spheres(*p, nullptr, o, SphereView{}, ImageFormat::Png)).ok());
        const std::string svg = render_spheres(*p, nullptr, o, parse_slice("y=4"), ImageFormat::Svg);
        EXPECT_EQ(count(svg, "<circle"), 0u);
    }
}

TEST(SphereErrors, BadInputsAreNamed) {
    Packing flat;
    flat.box = Container{100.0, 100.0};
    flat.push_back(50.0, 7.0, 7.0);
    RenderOptions o;
    expect_input_error([&] { render_spheres(flat, nullptr, o, SphereView{}, ImageFormat::Png); }, "3D");
    const Packing& p = pile();
    expect_input_error([&] { render_spheres(p, nullptr, o, parse_slice("z=-1"), ImageFormat::Png); }, "z=-1");
    expect_input_error([&] { render_spheres(p, nullptr, o, parse_slice("x=15"), ImageFormat::Png); }, "x=15");
    SphereView steep;
    steep.elevation = 90.0;
    expect_input_error([&] { render_spheres(p, nullptr, o, steep, ImageFormat::Png); }, "90");
    RenderOptions huge;
    huge.scale = 1e5;
    expect_input_error([&] { render_spheres(p, nullptr, huge, SphereView{}, ImageFormat::Png); }, "32767");
    const ContactGraph other = ContactGraph::build(pile(200, 10.0, true), 1e-6);
    RenderOptions coord;
    coord.coloring = Coloring::Coordination;
    expect_input_error([&] { render_spheres(p, &other, coord, SphereView{}, ImageFormat::Png); }, "contact graph");
}

// ------------------------------------------------------------ contacts and paths

namespace {

/// How red the reddest of the pixel at (x, y) and its 8 neighbours is: red
/// minus the mean of green and blue. The network on plain spheres and the
/// paths are red (about 150 and 170), the spheres, the box and the
/// background are grey or bluish (0 or below): a line through (x, y)
/// covers one of the pixels well, even antialiased and translucent.
double redness(const Png& img, double x, double y) {
    double best = -255.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const double px = x + dx, py = y + dy;
            if (px < 0 || py < 0 || px >= img.width() || py >= img.height()) continue;
            const Colour c = img.at(px, py);
            const double r = (c >> 16) & 0xFF, g = (c >> 8) & 0xFF, b = c & 0xFF;
            best = std::max(best, r - 0.5 * (g + b));
        }
    return best;
}

/// Two touching spheres of radius 2 on the floor of a 20 x 20 x 20 box, A at
/// (8, 10, 2) and B at (12, 10, 2), and C on top of A at (8, 10, 6).
Packing three_spheres() {
    Packing p = empty_box(20.0, 20.0, 20.0);
    p.push_back(8.0, 10.0, 2.0, 2.0);
    p.push_back(12.0, 10.0, 2.0, 2.0);
    p.push_back(8.0, 10.0, 6.0, 2.0);
    return p;
}

RenderOptions plain() {
    RenderOptions o;
    o.legend = false;
    return o;
}

}  // namespace

TEST(SphereContacts, PerspectiveDrawsSegmentsCentreToCentreAndToTheFloor) {
    const Packing p = three_spheres();
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    ASSERT_EQ(g.edges().size(), 4u) << "A-B, A-C and the floor under A and B";
    RenderOptions with = plain();
    with.contacts = true;
    const Png a(render_spheres(p, &g, plain(), SphereView{}, ImageFormat::Png));
    const Png b(render_spheres(p, &g, with, SphereView{}, ImageFormat::Png));
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a.width(), b.width());
    const auto l = rd::perspective_layout(p, plain(), SphereView{}.elevation, false);
    auto pixel = [&](rd::Vec3 q) {
        double x, y;
        l.camera.project(q, x, y);
        return std::pair{x, y};
    };
    // On the A-B and A-C segments and on B's floor contact (a quarter of the
    // way from B down): the network's colour, which the picture without it
    // does not have there.
    for (const rd::Vec3 q : {rd::Vec3{9.0, 10.0, 2.0}, rd::Vec3{8.0, 10.0, 4.6}, rd::Vec3{12.0, 10.0, 1.5}}) {
        const auto [x, y] = pixel(q);
        EXPECT_GT(redness(b, x, y), 40.0) << q.x << ", " << q.y << ", " << q.z;
        EXPECT_LT(redness(a, x, y), 10.0) << q.x << ", " << q.y << ", " << q.z;
    }
    // Off the network, on a sphere: faded towards the background.
    const auto [x, y] = pixel({12.0, 10.0 - 1.0, 3.2});
    EXPECT_LT(colour_distance(b.at(x, y), kBackground), colour_distance(a.at(x, y), kBackground) * 0.6)
        << std::hex << a.at(x, y) << " -> " << b.at(x, y);
    // Empty space above the pile stays empty.
    const auto [ex, ey] = pixel({10.0, 10.0, 12.0});
    EXPECT_EQ(b.at(ex, ey), kBackground);
}

TEST(SphereContacts, SliceDrawsTheContactsOfTheCutSpheresOnly) {
    const Packing p = three_spheres();
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    RenderOptions with = plain();
    with.contacts = true;
    {
        // y = 10 cuts all three through their centres: A-B, A-C, both floor contacts.
        const SphereView v = parse_slice("y=10");
        const ImageLayout l = rd::slice_scene(p, with, v).layout;
        const Png img(render_spheres(p, &g, with, v, ImageFormat::Png));
        const Png none(render_spheres(p, &g, plain(), v, ImageFormat::Png));
        ASSERT_TRUE(img.ok() && none.ok());
        for (const auto& [u, w] : {std::pair{9.0, 2.0}, std::pair{11.0, 2.0}, std::pair{8.0, 4.5},
                                   std::pair{8.0, 1.0}, std::pair{12.0, 0.5}}) {
            EXPECT_GT(redness(img, l.px(u), l.py(w)), 40.0) << u << ", " << w;
            EXPECT_LT(redness(none, l.px(u), l.py(w)), 10.0) << u << ", " << w;
        }
    }
    {
        // x = 11 cuts only B (|12 - 11| < 2): none of its contacts has a
        // second cut sphere, only its floor contact is drawn.
        const SphereView v = parse_slice("x=11");
        const ImageLayout l = rd::slice_scene(p, with, v).layout;
        const Png img(render_spheres(p, &g, with, v, ImageFormat::Png));
        ASSERT_TRUE(img.ok());
        EXPECT_GT(redness(img, l.px(10.0), l.py(1.0)), 40.0) << "B on the floor";
        EXPECT_LT(redness(img, l.px(10.0), l.py(2.0 + 1.9)), 10.0) << "nothing to C";
    }
    {
        // z = 3.9 cuts A and B near their tops (and C near its bottom): the
        // A-B contact joins the two small circles across the gap; the floor
        // is parallel to the plane, its contacts are not drawn.
        const SphereView v = parse_slice("z=3.9");
        const ImageLayout l = rd::slice_scene(p, with, v).layout;
        const Png img(render_spheres(p, &g, with, v, ImageFormat::Png));
        ASSERT_TRUE(img.ok());
        EXPECT_GT(redness(img, l.px(10.0), l.py(10.0)), 40.0);
    }
}

TEST(SphereTraces, PerspectiveDrawsThePathOverThePileAndRingsTheSphere) {
    const Packing p = three_spheres();
    // C's path: a fall at (8.3, 10) onto A... drawn as recorded: a fall from
    // above everything to (8, 10, 9), then a meridian of radius 3 around
    // (8, 10, 6) from the top down to (11, 10, 6), then a fall to (11, 10, 2)
    // (a made-up path: the drawing follows the record).
    DiscTrace t;
    t.disc = 2;
    t.dimension = 3;
    TraceSegment f;
    f.x0 = f.x1 = 8.0, f.y0 = f.y1 = 10.0, f.z0 = kInf, f.z1 = 9.0;
    TraceSegment r;
    r.kind = TraceSegment::Kind::Roll;
    r.x0 = 8.0, r.y0 = 10.0, r.z0 = 9.0, r.x1 = 11.0, r.y1 = 10.0, r.z1 = 6.0;
    r.pivot = 0;
    r.cx = 8.0, r.cy = 10.0, r.cz = 6.0, r.radius = 3.0;
    r.e1 = {0.0, 0.0, 1.0};
    r.e2 = {1.0, 0.0, 0.0};
    r.angle = std::numbers::pi / 2.0;
    TraceSegment f2;
    f2.x0 = f2.x1 = 11.0, f2.y0 = f2.y1 = 10.0, f2.z0 = 6.0, f2.z1 = 2.5;
    t.segments = {f, r, f2};
    RenderOptions traced = plain();
    traced.traces = {t};
    const Png a(render_spheres(p, nullptr, plain(), SphereView{}, ImageFormat::Png));
    const Png b(render_spheres(p, nullptr, traced, SphereView{}, ImageFormat::Png));
    ASSERT_TRUE(a.ok() && b.ok());
    const auto l = rd::perspective_layout(p, plain(), SphereView{}.elevation, false);
    const double s = std::sqrt(0.5);
    for (const rd::Vec3 q : {rd::Vec3{8.0, 10.0, 15.0}, rd::Vec3{8.0 + 3.0 * s, 10.0, 6.0 + 3.0 * s},
                             rd::Vec3{11.0, 10.0, 4.0}}) {
        double x, y;
        l.camera.project(q, x, y);
        EXPECT_GT(redness(b, x, y), 40.0) << q.x << ", " << q.y << ", " << q.z;
        EXPECT_LT(redness(a, x, y), 10.0) << q.x << ", " << q.y << ", " << q.z;
    }
    // The traced sphere (C, where it rests) is ringed.
    double cx, cy;
    const rd::Vec3 c{8.0, 10.0, 6.0};
    l.camera.project(c, cx, cy);
    const double rad = l.camera.focal * 2.0 / l.camera.depth(c);
    EXPECT_GT(redness(b, cx - rad, cy), 40.0);
    EXPECT_LT(redness(a, cx - rad, cy), 10.0);
    // Bad paths are named.
    RenderOptions flat = traced;
    flat.traces[0].dimension = 2;
    expect_input_error([&] { render_spheres(p, nullptr, flat, SphereView{}, ImageFormat::Png); }, "disc");
    RenderOptions past = traced;
    past.traces[0].disc = 3;
    expect_input_error([&] { render_spheres(p, nullptr, past, SphereView{}, ImageFormat::Png); }, "sphere 4");
    RenderOptions contacts = plain();
    contacts.contacts = true;
    expect_input_error([&] { render_spheres(p, nullptr, contacts, SphereView{}, ImageFormat::Png); }, "--contacts");

    // A vertical slice shows the path from the side, a horizontal one from above.
    const SphereView side = parse_slice("y=10");
    const ImageLayout sl = rd::slice_scene(p, traced, side).layout;
    const Png slice(render_spheres(p, nullptr, traced, side, ImageFormat::Png));
    ASSERT_TRUE(slice.ok());
    EXPECT_GT(redness(slice, sl.px(8.0), sl.py(15.0)), 40.0) << "the fall";
    EXPECT_GT(redness(slice, sl.px(8.0 + 3.0 * s), sl.py(6.0 + 3.0 * s)), 40.0) << "the roll";
    const SphereView top = parse_slice("z=3");
    const ImageLayout tl = rd::slice_scene(p, traced, top).layout;
    const Png above(render_spheres(p, nullptr, traced, top, ImageFormat::Png));
    ASSERT_TRUE(above.ok());
    EXPECT_GT(redness(above, tl.px(9.5), tl.py(10.0)), 40.0) << "the roll seen from above";
}
