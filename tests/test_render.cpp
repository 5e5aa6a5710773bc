// Pictures of packings: the documented size rule, the colours of decoded PNG
// pixels, the elements of the SVG, the frames of the filling process, and the
// `pourpack render` command.
#include <cairo.h>
#include <gtest/gtest.h>

#include "decoded_png.hpp"
#include "test_support.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/render.hpp"

namespace fs = std::filesystem;
using namespace pourpack;
using namespace pourpack::render;

namespace {

// ------------------------------------------------------------------ helpers

using Png = pourpack::testing::DecodedPng;

std::string hex(Colour c) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%06x", c);
    return buf;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
    return n;
}

/// The paper's default case, small enough for every test: 512 x 512, R = 7.
const Packing& paper_packing() {
    static const Packing p = [] {
        DepositionOptions o;
        o.box = {512.0, 512.0};
        o.radii = RadiusDistribution::mono(7.0);
        o.seed = 1;
        Deposition d(o);
        d.compute();
        return d.packing();
    }();
    return p;
}

const Packing& poly_packing() {
    static const Packing p = [] {
        DepositionOptions o;
        o.box = {200.0, 150.0};
        o.radii = RadiusDistribution::uniform(3.0, 7.0);
        o.seed = 3;
        Deposition d(o);
        d.compute();
        return d.packing();
    }();
    return p;
}

ContactGraph contacts_of(const Packing& p) { return ContactGraph::build(p, 1e-6 * p.min_radius()); }

/// Two discs in a 100 x 60 box with a clear gap between them: disc 0 at
/// (25, 30) r 10, disc 1 at (70, 10) r 10 (on the floor).
Packing two_discs() {
    Packing p;
    p.box = {100.0, 60.0};
    p.push_back(25.0, 30.0, 10.0);
    p.push_back(70.0, 10.0, 10.0);
    return p;
}

using pourpack::testing::CliResult;
using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("render", name); }
CliResult run(const std::string& args) { return pourpack::testing::run_cli("render", args); }

}  // namespace

// ------------------------------------------------------------------ names

TEST(RenderNames, ColoringsParseAndBadOnesNameTheValue) {
    EXPECT_EQ(parse_coloring("none"), Coloring::None);
    EXPECT_EQ(parse_coloring("radius"), Coloring::Radius);
    EXPECT_EQ(parse_coloring("coordination"), Coloring::Coordination);
    EXPECT_EQ(parse_coloring("order"), Coloring::Order);
    EXPECT_EQ(parse_coloring("cluster"), Coloring::Cluster);
    try {
        parse_coloring("rainbow");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'rainbow'"), std::string::npos) << e.what();
    }
}

TEST(RenderNames, FormatComesFromTheExtension) {
    EXPECT_EQ(image_format("a/b.png"), ImageFormat::Png);
    EXPECT_EQ(image_format("B.SVG"), ImageFormat::Svg);
    EXPECT_EQ(image_format("x.pdf"), ImageFormat::Pdf);
    EXPECT_THROW(image_format("x.jpg"), InputError);
    EXPECT_THROW(image_format("dir.png/file"), InputError);
}

// ------------------------------------------------------------------ size rule

TEST(RenderLayout, DefaultPutsTheLongerSideAt1024Pixels) {
    Packing p = two_discs();
    p.box = {512.0, 512.0};
    RenderOptions o;
    ImageLayout l = image_layout(p, o);
    EXPECT_DOUBLE_EQ(l.scale, 2.0);
    EXPECT_DOUBLE_EQ(l.ui, 1.0);
    EXPECT_EQ(l.width, 1056);
    EXPECT_EQ(l.height, 1056);  // no legend without a colouring
    o.coloring = Coloring::Order;
    l = image_layout(p, o);
    EXPECT_EQ(l.legend_height, 64);
    EXPECT_EQ(l.height, 1056 + 64);
    o.legend = false;
    EXPECT_EQ(image_layout(p, o).height, 1056);
}

TEST(RenderLayout, ScaleAndWidthFollowTheDocumentedFormulas) {
    Packing p = two_discs();  // 100 x 60
    RenderOptions o;
    o.scale = 3.0;
    ImageLayout l = image_layout(p, o);
    EXPECT_EQ(l.width, 300 + 32);
    EXPECT_EQ(l.height, 180 + 32);
    o.scale = 0.0;
    o.width_px = 532;  // (532 - 32) / 100 = 5 px per unit, 500 px <= 1024: u = 1
    l = image_layout(p, o);
    EXPECT_DOUBLE_EQ(l.scale, 5.0);
    EXPECT_EQ(l.width, 532);
    EXPECT_EQ(l.height, 300 + 32);
    o.width_px = 4096;  // beyond 1024 px the margins grow: s = W / (L + M / 32)
    o.coloring = Coloring::Radius;
    l = image_layout(p, o);
    const double s = 4096.0 / (100.0 + 100.0 / 32.0), u = s * 100.0 / 1024.0;
    EXPECT_NEAR(l.scale, s, 1e-12);
    EXPECT_NEAR(l.ui, u, 1e-12);
    EXPECT_EQ(l.width, 4096);
    EXPECT_EQ(l.height, std::lround(60.0 * s + 32.0 * u) + std::lround(64.0 * u));
}

TEST(RenderLayout, OpenBoxUsesTheHighestDiscTop) {
    Packing p = two_discs();
    p.box.height = std::numeric_limits<double>::infinity();
    const ImageLayout l = image_layout(p, {});
    EXPECT_DOUBLE_EQ(l.box_height, 40.0);  // disc 0: 30 + 10
    EXPECT_DOUBLE_EQ(l.scale, 1024.0 / 100.0);
    EXPECT_EQ(l.height, std::lround(40.0 * 10.24 + 32.0));
}

TEST(RenderLayout, BadOrHugeSizesAreInputErrors) {
    const Packing p = two_discs();
    RenderOptions o;
    o.scale = 2.0;
    o.width_px = 500;
    EXPECT_THROW(image_layout(p, o), InputError);  // both
    o.width_px = 0;
    o.scale = -1.0;
    EXPECT_THROW(image_layout(p, o), InputError);
    o.scale = 1000.0;  // 100 000 px wide
    EXPECT_THROW(image_layout(p, o), InputError);
    o.scale = 0.0;
    o.width_px = 10;
    EXPECT_THROW(image_layout(p, o), InputError);
}

// ------------------------------------------------------------------ colours

TEST(RenderColours, ClustersAreComponentsOfTheDiscGraphRankedBySize) {
    // Discs 0-1-2 touch, 3-4 touch, 5 is alone; 2 and 4 touch the floor,
    // which must not join the two clusters.
    const std::size_t n = 6;
    const auto floor = static_cast<std::uint32_t>(n + wall_offset(Wall::Floor, 2));
    const ContactGraph g(n, {{1, 0}, {2, 1}, {4, 3}, {floor, 2}, {floor, 4}});
    const std::vector<std::uint32_t> c = contact_clusters(g);
    EXPECT_EQ(c, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 2}));
    Packing p;
    for (std::size_t i = 0; i < n; ++i) p.push_back(10.0 * i + 5.0, 5.0, 1.0);
    const std::vector<Colour> colours = disc_colours(p, g, Coloring::Cluster);
    EXPECT_EQ(colours[0], colours[2]);
    EXPECT_NE(colours[0], colours[3]);
    EXPECT_EQ(colours[5], cluster_colour(2, 1));  // isolated: the grey
}

TEST(RenderColours, ClustersOfEqualSizeRankByTheirSmallestDisc) {
    // {2, 3} and {4, 5} (pairs), {0, 6, 7} joined last to first; 1 alone.
    const ContactGraph g(8, {{3, 2}, {5, 4}, {7, 6}, {6, 0}});
    EXPECT_EQ(contact_clusters(g), (std::vector<std::uint32_t>{0, 3, 1, 1, 2, 2, 0, 0}));
    EXPECT_TRUE(contact_clusters(ContactGraph(0, {})).empty());
}

TEST(RenderColours, CoordinationCountsDiscContactsOnly) {
    const std::size_t n = 3;
    const auto left = static_cast<std::uint32_t>(n + wall_offset(Wall::Left, 2));
    const ContactGraph g(n, {{1, 0}, {2, 0}, {left, 0}});
    Packing p;
    for (std::size_t i = 0; i < n; ++i) p.push_back(10.0 * i + 5.0, 5.0, 1.0);
    const std::vector<Colour> c = disc_colours(p, g, Coloring::Coordination);
    EXPECT_EQ(c[0], coordination_colour(2));  // the wall does not count
    EXPECT_EQ(c[1], coordination_colour(1));
    EXPECT_NE(coordination_colour(2), coordination_colour(4));
}

TEST(RenderColours, OrderAndRadiusSpanTheWholeMap) {
    Packing p;
    p.push_back(5.0, 5.0, 1.0);
    p.push_back(15.0, 5.0, 2.0);
    p.push_back(25.0, 5.0, 3.0);
    const ContactGraph g(3, {});
    const auto order = disc_colours(p, g, Coloring::Order);
    EXPECT_EQ(order.front(), colour_map(0.0));
    EXPECT_EQ(order[1], colour_map(0.5));
    EXPECT_EQ(order.back(), colour_map(1.0));
    EXPECT_EQ(disc_colours(p, g, Coloring::Radius), order);  // radii 1, 2, 3 in order
    EXPECT_NE(colour_map(0.0), colour_map(1.0));
}

TEST(RenderColours, GraphOfAnotherPackingIsRefused) {
    const Packing p = two_discs();
    EXPECT_THROW(disc_colours(p, ContactGraph(5, {}), Coloring::Coordination), InputError);
}

// ------------------------------------------------------------------ PNG

TEST(RenderPng, DecodesToTheLayoutSizeWithDiscAndGapAndWallColours) {
    const Packing p = two_discs();
    const ContactGraph g(2, {});
    RenderOptions o;
    o.coloring = Coloring::Radius;
    o.scale = 4.0;
    const ImageLayout l = image_layout(p, o);
    const Png png(render_image(p, g, o, ImageFormat::Png));
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(png.width(), l.width);
    EXPECT_EQ(png.height(), l.height);
    EXPECT_EQ(png.width(), 400 + 32);
    const std::vector<Colour> colours = disc_colours(p, g, Coloring::Radius);
    for (std::size_t i = 0; i < p.size(); ++i)
        EXPECT_EQ(hex(png.at(l.px(p.x[i]), l.py(p.y[i]))), hex(colours[i])) << "disc " << i;
    EXPECT_EQ(hex(png.at(l.px(50.0), l.py(45.0))), hex(kBackground));               // the gap
    EXPECT_EQ(hex(png.at(l.px(0.0) - 1.5 * l.ui, l.py(30.0))), hex(kWallColour));   // left wall band
    EXPECT_EQ(hex(png.at(l.px(50.0), l.py(0.0) + 1.5 * l.ui)), hex(kWallColour));   // floor
    EXPECT_EQ(hex(png.at(l.px(50.0), l.py(60.0) - 1.5 * l.ui)), hex(kWallColour));  // lid
}

TEST(RenderPng, EveryDiscCentreOfThePaperCaseHasItsColour) {
    const Packing& p = paper_packing();
    const ContactGraph g = contacts_of(p);
    for (Coloring c : {Coloring::None, Coloring::Coordination, Coloring::Order, Coloring::Cluster}) {
        RenderOptions o;
        o.coloring = c;
        const ImageLayout l = image_layout(p, o);
        const Png png(render_image(p, g, o, ImageFormat::Png));
        ASSERT_TRUE(png.ok());
        ASSERT_EQ(png.width(), 1056);
        const std::vector<Colour> colours = disc_colours(p, g, c);
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < p.size(); ++i) wrong += png.at(l.px(p.x[i]), l.py(p.y[i])) != colours[i];
        EXPECT_EQ(wrong, 0u) << coloring_name(c);
    }
}

TEST(RenderPng, ContactsRunFromTheCentreToTheWall) {
    const Packing p = two_discs();
    const auto floor = static_cast<std::uint32_t>(2 + wall_offset(Wall::Floor, 2));
    const ContactGraph g(2, {{floor, 1}});  // disc 1 rests on the floor
    RenderOptions o;
    o.scale = 4.0;
    const ImageLayout l = image_layout(p, o);
    const double x = l.px(70.0), y = l.py(5.0);  // between disc 1's centre and the floor
    const Png without(render_image(p, g, o, ImageFormat::Png));
    EXPECT_EQ(hex(without.at(x, y)), hex(kPlainDisc));
    o.contacts = true;
    const Png with(render_image(p, g, o, ImageFormat::Png));
    EXPECT_NE(hex(with.at(x, y)), hex(kPlainDisc));
    EXPECT_EQ(hex(with.at(l.px(70.0) + 8.0, y)), hex(kPlainDisc));            // beside the segment
    EXPECT_EQ(hex(with.at(l.px(25.0), l.py(20.0) + 4.0)), hex(kBackground));  // disc 0 has none
}

TEST(RenderPng, APeriodicBoxTilesAcrossItsSeamWithoutSideWalls) {
    // Disc 0 crosses the seam x = 0 (centre 4, radius 10): its copy at 104
    // fills the strip 94..100 on the right; disc 1 touches it across the
    // seam (centre 90: the gap 100 - 90 + 4 = 14 < 20), so its contact runs
    // to the right edge and again from the left edge.
    Packing p;
    p.box = {100.0, 60.0};
    p.box.periodic = true;
    p.push_back(4.0, 30.0, 10.0);
    p.push_back(90.0, 30.0, 10.0);
    const ContactGraph g(2, {{1, 0}});
    RenderOptions o;
    o.coloring = Coloring::Radius;
    o.scale = 4.0;
    const ImageLayout l = image_layout(p, o);
    const std::vector<Colour> colours = disc_colours(p, g, Coloring::Radius);
    const Png png(render_image(p, g, o, ImageFormat::Png));
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(hex(png.at(l.px(97.0), l.py(35.0))), hex(colours[0]));  // the copy, inside the box
    EXPECT_EQ(hex(png.at(l.px(100.0) + 0.5 * l.margin, l.py(35.0))), hex(kBackground));  // masked margin
    EXPECT_EQ(hex(png.at(l.px(0.0) - 1.5 * l.ui, l.py(45.0))), hex(kBackground));  // no left wall
    EXPECT_EQ(hex(png.at(l.px(50.0), l.py(0.0) + 1.5 * l.ui)), hex(kWallColour));  // the floor stays
    // The contact: drawn near both edges on the line y = 30, not across the middle.
    o.contacts = true;
    const Png with(render_image(p, g, o, ImageFormat::Png));
    EXPECT_NE(hex(with.at(l.px(99.0), l.py(30.0))), hex(png.at(l.px(99.0), l.py(30.0))));
    EXPECT_NE(hex(with.at(l.px(1.0), l.py(30.0))), hex(png.at(l.px(1.0), l.py(30.0))));
    EXPECT_EQ(hex(with.at(l.px(50.0), l.py(30.0))), hex(kBackground));
}

// ------------------------------------------------------------------ SVG, PDF

TEST(RenderSvg, OneCircleElementPerDiscPlusTheWalls) {
    const Packing& p = poly_packing();
    const ContactGraph g = contacts_of(p);
    for (Coloring c : {Coloring::None, Coloring::Radius, Coloring::Coordination, Coloring::Cluster}) {
        RenderOptions o;
        o.coloring = c;
        const std::string svg = render_image(p, g, o, ImageFormat::Svg);
        EXPECT_EQ(count(svg, "<circle"), p.size()) << coloring_name(c);
        EXPECT_EQ(count(svg, "class=\"wall\""), 4u);
        for (const char* wall : {"floor", "left", "right", "lid"})
            EXPECT_EQ(count(svg, std::string("id=\"") + wall + "\""), 1u) << wall;
        EXPECT_EQ(count(svg, "<g id=\"contacts\""), 0u);
        EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
    }
}

TEST(RenderSvg, CirclesHaveTheDiscGeometryAndContactsOneLineEach) {
    const Packing p = two_discs();
    const auto floor = static_cast<std::uint32_t>(2 + wall_offset(Wall::Floor, 2));
    const ContactGraph g(2, {{floor, 1}});
    RenderOptions o;
    o.scale = 2.0;
    o.contacts = true;
    const std::string svg = render_image(p, g, o, ImageFormat::Svg);
    // px = 16 + 2 x, py = 16 + 2 (60 - y)
    EXPECT_NE(svg.find("<circle cx=\"66\" cy=\"76\" r=\"20\" fill=\"" + hex(kPlainDisc) + "\"/>"), std::string::npos)
        << svg;
    EXPECT_NE(svg.find("<circle cx=\"156\" cy=\"116\" r=\"20\""), std::string::npos);
    const std::size_t group = svg.find("<g id=\"contacts\"");
    ASSERT_NE(group, std::string::npos);
    EXPECT_EQ(count(svg.substr(group), "<line"), 1u);
    EXPECT_NE(svg.find("<line x1=\"156\" y1=\"116\" x2=\"156\" y2=\"136\"/>"), std::string::npos);
}

TEST(RenderSvg, OpenBoxHasThreeWalls) {
    Packing p = two_discs();
    p.box.height = std::numeric_limits<double>::infinity();
    const std::string svg = render_image(p, ContactGraph(2, {}), {}, ImageFormat::Svg);
    EXPECT_EQ(count(svg, "class=\"wall\""), 3u);
    EXPECT_EQ(count(svg, "id=\"lid\""), 0u);
}

TEST(RenderPdf, IsAPdfDocument) {
    const Packing& p = poly_packing();
    RenderOptions o;
    o.coloring = Coloring::Radius;
    o.contacts = true;
    const std::string pdf = render_image(p, contacts_of(p), o, ImageFormat::Pdf);
    EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
    EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
}

// ------------------------------------------------------------------ frames

TEST(RenderFrames, FrameDiscCountsRoundUp) {
    EXPECT_EQ(frame_discs(10, 3, 1), 4u);
    EXPECT_EQ(frame_discs(10, 3, 2), 7u);
    EXPECT_EQ(frame_discs(10, 3, 3), 10u);
    EXPECT_EQ(frame_discs(1347, 6, 6), 1347u);
}

TEST(RenderFrames, KSnapshotsOfTheGrowingPackingAndOneContactSheet) {
    const Packing& p = paper_packing();
    const ContactGraph g = contacts_of(p);
    RenderOptions o;
    o.coloring = Coloring::Order;
    o.scale = 1.0;
    const ImageLayout l = image_layout(p, o);
    std::map<std::string, std::string> files;
    render_frames(p, g, o, 4, [&](const std::string& name, const std::string& bytes) { files[name] = bytes; });
    ASSERT_EQ(files.size(), 5u);
    for (const char* name : {"frame_01.png", "frame_02.png", "frame_03.png", "frame_04.png", "contact_sheet.png"})
        EXPECT_TRUE(files.count(name)) << name;
    const std::vector<Colour> colours = disc_colours(p, g, Coloring::Order);
    const std::size_t last = p.size() - 1, first_of_2 = frame_discs(p.size(), 4, 1);
    for (int k = 1; k <= 4; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%02d.png", k);
        const Png png(files[name]);
        ASSERT_TRUE(png.ok());
        EXPECT_EQ(png.width(), l.width);
        EXPECT_EQ(png.height(), l.height);
        // The first disc is in every frame with its final colour; the last
        // only in the last frame; the first disc of frame 2 from frame 2 on.
        EXPECT_EQ(hex(png.at(l.px(p.x[0]), l.py(p.y[0]))), hex(colours[0])) << name;
        EXPECT_EQ(hex(png.at(l.px(p.x[last]), l.py(p.y[last]))), hex(k == 4 ? colours[last] : kBackground)) << name;
        EXPECT_EQ(hex(png.at(l.px(p.x[first_of_2]), l.py(p.y[first_of_2]))),
                  hex(k >= 2 ? colours[first_of_2] : kBackground))
            << name;
    }
    const Png sheet(files["contact_sheet.png"]);
    ASSERT_TRUE(sheet.ok());
    EXPECT_GT(sheet.width(), 2 * 200);  // 2 x 2 tiles
}

TEST(RenderFrames, BadFrameCountsAreInputErrors) {
    const Packing p = two_discs();
    const ContactGraph g(2, {});
    const FileSink ignore = [](const std::string&, const std::string&) {};
    EXPECT_THROW(render_frames(p, g, {}, 0, ignore), InputError);
    EXPECT_THROW(render_frames(p, g, {}, 3, ignore), InputError);  // more frames than discs
}

// ------------------------------------------------------------------ command line

class RenderCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() { dir_ = pourpack::testing::generate_small_packing("render"); }
    static fs::path dir_;
};
fs::path RenderCli::dir_;

TEST_F(RenderCli, WritesEachFormat) {
    for (const char* ext : {"png", "svg", "pdf"}) {
        const fs::path out = scratch(std::string("pic.") + ext);
        const CliResult r = run("render " + dir_.string() + " --color radius --contacts --out " + out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_TRUE(fs::exists(out)) << ext;
    }
    const fs::path png = scratch("sized.png");
    ASSERT_EQ(run("render " + dir_.string() + " --width-px 640 --out " + png.string()).status, 0);
    const Png decoded(slurp(png));
    ASSERT_TRUE(decoded.ok());
    EXPECT_EQ(decoded.width(), 640);
}

TEST_F(RenderCli, FramesWriteAFolder) {
    const fs::path out = scratch("frames");
    const CliResult r = run("render " + dir_.string() + " --frames 3 --color order --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f : {"frame_01.png", "frame_02.png", "frame_03.png", "contact_sheet.png"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
}

TEST_F(RenderCli, BadInputExitsTwoNamingTheValueAndWritesNothing) {
    const fs::path out = scratch("bad.png");
    pourpack::testing::expect_bad_cli_cases("render", "render " + dir_.string(), "--out " + out.string(),
                                            {
                                                {"--color rainbow", "rainbow"},
                                                {"--scale abc", "abc"},
                                                {"--scale 2 --width-px 300", "--width-px"},
                                                {"--width-px 10", "10"},
                                            },
                                            out);
    const CliResult ext = run("render " + dir_.string() + " --out " + scratch("pic.jpg").string());
    EXPECT_EQ(ext.status, 2);
    EXPECT_NE(ext.err.find("pic.jpg"), std::string::npos) << ext.err;
    const CliResult missing = run("render " + scratch("nowhere").string() + " --out " + out.string());
    EXPECT_EQ(missing.status, 2);
    const fs::path frames = scratch("no-frames");
    EXPECT_EQ(run("render " + dir_.string() + " --frames 0 --out " + frames.string()).status, 2);
    EXPECT_FALSE(fs::exists(frames));
}

// ------------------------------------------------------------------ overlaps

namespace {

/// Discs 0 and 1 overlap (centres 15 apart, radii 10); disc 2 stands apart.
Packing overlapping_discs() {
    Packing p;
    p.box = {100.0, 60.0};
    p.push_back(25.0, 30.0, 10.0);
    p.push_back(40.0, 30.0, 10.0);
    p.push_back(75.0, 20.0, 10.0);
    return p;
}

std::size_t pixels_of(const Png& png, Colour c) {
    std::size_t n = 0;
    for (int y = 0; y < png.height(); ++y)
        for (int x = 0; x < png.width(); ++x) n += png.at(x, y) == c;
    return n;
}

}  // namespace

TEST(RenderOverlaps, AnOverlappingPairIsRingedAndJoinedInRed) {
    const Packing p = overlapping_discs();
    const ContactGraph g = contacts_of(p);
    RenderOptions o;
    o.scale = 4.0;
    const ImageLayout l = image_layout(p, o);
    const Png plain(render_image(p, g, o, ImageFormat::Png));
    ASSERT_TRUE(plain.ok());
    EXPECT_EQ(pixels_of(plain, kOverlapColour), 0u) << "no overlaps given, nothing red";
    o.overlaps = {{0, 1}};
    const Png marked(render_image(p, g, o, ImageFormat::Png));
    ASSERT_TRUE(marked.ok());
    // The segment between the centres (3 px wide at this scale) ...
    EXPECT_EQ(hex(marked.at(l.px(32.5), l.py(30.0))), hex(kOverlapColour));
    EXPECT_EQ(hex(marked.at(l.px(32.5), l.py(30.0) + 6.0)), hex(kPlainDisc));  // beside it
    // ... and a ring just inside the edge of both discs of the pair,
    EXPECT_EQ(hex(marked.at(l.px(25.0) - 38.5, l.py(30.0))), hex(kOverlapColour));
    EXPECT_EQ(hex(marked.at(l.px(40.0) + 38.5, l.py(30.0))), hex(kOverlapColour));
    EXPECT_EQ(hex(marked.at(l.px(25.0), l.py(30.0) - 38.5)), hex(kOverlapColour));
    EXPECT_EQ(hex(marked.at(l.px(25.0) - 30.0, l.py(30.0))), hex(kPlainDisc));  // inside the ring
    // but not on the disc that overlaps nothing.
    EXPECT_EQ(hex(marked.at(l.px(75.0) + 38.5, l.py(20.0))), hex(kPlainDisc));
    EXPECT_EQ(hex(marked.at(l.px(75.0), l.py(20.0))), hex(kPlainDisc));
    // The SVG has them as two overlap circles and one line besides its discs.
    const std::string svg = render_image(p, g, o, ImageFormat::Svg);
    EXPECT_EQ(count(svg, "<circle class=\"overlap\""), 2u);
    EXPECT_EQ(count(svg, "<circle"), 5u);
    EXPECT_EQ(count(svg, "stroke=\"" + hex(kOverlapColour) + "\""), 3u);
}

TEST(RenderOverlaps, TheCommandMarksTheOverlapsOfAPackingFromElsewhere) {
    const fs::path dir = scratch("overlaps");
    fs::create_directories(dir);
    const fs::path bad = dir / "bad.csv", good = dir / "good.csv";
    pourpack::testing::spit(bad, "id,x,y,r\n1,25,30,10\n2,40,30,10\n3,75,20,10\n");
    pourpack::testing::spit(good, "id,x,y,r\n1,15,30,10\n2,40,30,10\n3,75,20,10\n");
    const Packing p = overlapping_discs();
    RenderOptions o;
    o.scale = 4.0;
    const ImageLayout l = image_layout(p, o);
    const fs::path out = dir / "bad.png";
    CliResult r = run("render " + bad.string() + " --width 100 --height 60 --scale 4 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("1 overlapping pair"), std::string::npos) << r.err;
    const Png png(slurp(out));
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(png.width(), l.width);
    EXPECT_EQ(hex(png.at(l.px(32.5), l.py(30.0))), hex(kOverlapColour));
    EXPECT_EQ(hex(png.at(l.px(25.0) - 38.5, l.py(30.0))), hex(kOverlapColour));
    EXPECT_EQ(hex(png.at(l.px(75.0) + 38.5, l.py(20.0))), hex(kPlainDisc));
    // Without an overlap, nothing is red.
    r = run("render " + good.string() + " --width 100 --height 60 --scale 4 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const Png clean(slurp(out));
    ASSERT_TRUE(clean.ok());
    EXPECT_EQ(pixels_of(clean, kOverlapColour), 0u);
}
