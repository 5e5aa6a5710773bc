// The one folder loader (folder.hpp): load_folder, parse_summary and
// check_box on folders written by hand, each case naming what it reads or
// what it must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace pourpack;
using pourpack::testing::expect_input_error;
using pourpack::testing::spit;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct TempDir : pourpack::testing::TempDir {
    TempDir() : pourpack::testing::TempDir("folder") {}
};

/// A summary.json as generate writes it, reduced to what readers use; `extra`
/// goes into "parameters" as written (e.g. "\"neck\": 0.2, "), `top` beside
/// it (e.g. "\"n\": 3, ").
std::string summary_json(const std::string& width, const std::string& height, const std::string& extra = "",
                         const std::string& top = "") {
    return "{" + top + "\"parameters\": {" + extra + "\"width\": " + width + ", \"height\": " + height +
           "}}\n";
}

/// Three unit discs on the floor: disc 1 against the left wall, disc 3 1.8
/// right of it and disc 2 1.6 right of disc 3. As hard discs (contact at 2)
/// 1-3 and 3-2 touch; with a neck of 0.6 (contact radius sqrt(1 - 0.36) =
/// 0.8, contact at 1.6) only 3-2 does.
Packing three_discs() {
    Packing p;
    p.box = Container{10.0, 8.0};
    p.push_back(1.0, 1.0, 1.0);
    p.push_back(4.4, 1.0, 1.0);
    p.push_back(2.8, 1.0, 1.0);
    return p;
}

/// Writes particles.csv of three_discs() and a summary (width 10, height 8).
void write_csv_folder(const TempDir& d, const std::string& summary_extra = "") {
    io::write_particles_csv(d.file("particles.csv"), three_discs());
    spit(d.file("summary.json"), summary_json("10", "8", summary_extra));
}

bool has_edge(const ContactGraph& g, std::uint32_t row, std::uint32_t col) {
    for (const Edge& e : g.edges())
        if (e.row == row && e.col == col) return true;
    return false;
}

}  // namespace

// ---------------------------------------------------------------- parse_summary

TEST(ParseSummary, ReadsTheBoxAndTheParameters) {
    const FolderSummary s =
        parse_summary(summary_json("512", "256", "\"eps\": 7e-06, \"neck\": 0.5, \"zone\": 3, "), "s.json");
    EXPECT_TRUE(s.present);
    EXPECT_EQ(s.box.dimension, 2);
    EXPECT_EQ(s.box.width, 512.0);
    EXPECT_EQ(s.box.height, 256.0);
    EXPECT_TRUE(s.box.has_lid());
    EXPECT_EQ(s.eps, 7e-06);
    EXPECT_EQ(s.neck, 0.5);
    EXPECT_EQ(s.zone, 3.0);
    EXPECT_NE(s.json.find("\"zone\": 3"), std::string::npos) << "the text is kept";
}

TEST(ParseSummary, DefaultsAndAnOpenTop) {
    const FolderSummary s = parse_summary(summary_json("30", "null"), "s.json");
    EXPECT_FALSE(s.box.has_lid());
    EXPECT_EQ(s.box.height, kInf);
    EXPECT_EQ(s.eps, 0.0);
    EXPECT_EQ(s.neck, 0.0);
    EXPECT_EQ(s.zone, 4.0);
    // null eps / neck / zone are the defaults too.
    const FolderSummary t =
        parse_summary(summary_json("30", "40", "\"eps\": null, \"neck\": null, \"zone\": null, "), "s.json");
    EXPECT_EQ(t.eps, 0.0);
    EXPECT_EQ(t.neck, 0.0);
    EXPECT_EQ(t.zone, 4.0);
}

TEST(ParseSummary, ThreeDimensionalBoxesReadTheirDepth) {
    const FolderSummary s = parse_summary(summary_json("10", "30", "\"depth\": 20, ", "\"dimension\": 3, "), "s.json");
    EXPECT_EQ(s.box.dimension, 3);
    EXPECT_EQ(s.box.width, 10.0);
    EXPECT_EQ(s.box.depth, 20.0);
    EXPECT_EQ(s.box.height, 30.0);
    EXPECT_EQ(s.box.wall_count(), 6);
    // "dimension": 2 written out is the 2D box; a 2D box ignores a depth.
    const FolderSummary two = parse_summary(summary_json("10", "30", "\"depth\": 20, ", "\"dimension\": 2, "), "s.json");
    EXPECT_EQ(two.box.dimension, 2);
    expect_input_error([] { (void)parse_summary(summary_json("10", "30", "", "\"dimension\": 3, "), "s.json"); },
                       {"s.json", "'depth' is missing"});
    expect_input_error(
        [] { (void)parse_summary(summary_json("10", "30", "\"depth\": -1, ", "\"dimension\": 3, "), "s.json"); },
        {"s.json", "depth", "-1"});
    expect_input_error(
        [] { (void)parse_summary(summary_json("1e200", "1e200", "\"depth\": 1e200, ", "\"dimension\": 3, "), "s.json"); },
        {"s.json", "volume overflows"});
    for (const char* dim : {"4", "1", "2.5", "0"})
        expect_input_error(
            [&] { (void)parse_summary(summary_json("10", "30", "", std::string("\"dimension\": ") + dim + ", "), "s.json"); },
            {"s.json", "dimension must be 2 or 3", dim});
    expect_input_error([] { (void)parse_summary(summary_json("10", "30", "", "\"dimension\": \"3\", "), "s.json"); },
                       {"s.json", "'dimension' is not a number"});
}

TEST(ParseSummary, RefusesBadBoxesNamingTheValue) {
    struct Case {
        std::string width, height, needle;
    };
    const std::vector<Case> cases = {
        {"-5", "100", "-5"},
        {"0", "100", "width must be a finite positive number, got 0"},
        {"100", "-0.5", "height"},
        {"100", "0", "height"},
        {"1e308", "100", "area overflows"},  // L * H is not finite
        {"1e400", "100", "1e400"},           // a literal beyond the largest double
        {"\"512\"", "100", "'width' is not a number"},
        {"true", "100", "'width' is not a number"},
        {"100", "[1]", "'height' is not a number"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.width + " x " + c.height);
        expect_input_error([&] { (void)parse_summary(summary_json(c.width, c.height), "dir/summary.json"); },
                           {"dir/summary.json", c.needle});
    }
    expect_input_error([] { (void)parse_summary("{\"parameters\": {\"height\": 5}}", "s.json"); },
                       {"s.json", "'width' is missing"});
    expect_input_error([] { (void)parse_summary("{\"parameters\": {\"width\": 5}}", "s.json"); },
                       {"s.json", "'height' is missing"});
}

TEST(ParseSummary, RefusesNegativeOrNonNumericParameters) {
    expect_input_error([] { (void)parse_summary(summary_json("10", "10", "\"eps\": -1e-6, "), "s.json"); },
                       {"s.json", "eps must be >= 0", "-9.9999999999999995e-07"});
    expect_input_error([] { (void)parse_summary(summary_json("10", "10", "\"neck\": -0.25, "), "s.json"); },
                       {"s.json", "neck must be >= 0", "-0.25"});
    expect_input_error([] { (void)parse_summary(summary_json("10", "10", "\"zone\": -2, "), "s.json"); },
                       {"s.json", "zone must be", "-2"});
    expect_input_error([] { (void)parse_summary(summary_json("10", "10", "\"eps\": \"small\", "), "s.json"); },
                       {"s.json", "'eps' is not a number"});
    expect_input_error([] { (void)parse_summary(summary_json("10", "10", "\"neck\": 1e999, "), "s.json"); },
                       {"s.json", "1e999"});
}

TEST(ParseSummary, RefusesWhatIsNotASummary) {
    expect_input_error([] { (void)parse_summary("", "s.json"); }, {"s.json"});
    expect_input_error([] { (void)parse_summary("{\"n\": 3", "s.json"); }, {"s.json"});
    expect_input_error([] { (void)parse_summary("[1, 2]", "s.json"); }, {"s.json", "not a JSON object"});
    expect_input_error([] { (void)parse_summary("{\"n\": 3}", "s.json"); }, {"s.json", "\"parameters\""});
    expect_input_error([] { (void)parse_summary("{\"parameters\": 5}", "s.json"); }, {"s.json", "\"parameters\""});
}

// ---------------------------------------------------------------- check_box

TEST(CheckBox, AcceptsFinitePositiveBoxesAndAnOpenTop) {
    EXPECT_NO_THROW(check_box(Container{512, 512}, "box"));
    EXPECT_NO_THROW(check_box(Container{1e-3, 1e6}, "box"));
    EXPECT_NO_THROW(check_box(Container{1e12, kInf}, "box"));  // open top: allowed by default
    Container c{10, 20};
    c.dimension = 3;
    c.depth = 5;
    EXPECT_NO_THROW(check_box(c, "box"));
}

TEST(CheckBox, RefusesEveryBadSideNamingIt) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expect_input_error([] { check_box(Container{-5, 10}, "here"); }, {"here", "width", "-5"});
    expect_input_error([] { check_box(Container{0, 10}, "here"); }, {"here", "width", "got 0"});
    expect_input_error([&] { check_box(Container{nan, 10}, "here"); }, {"here", "width", "nan"});
    expect_input_error([] { check_box(Container{kInf, 10}, "here"); }, {"here", "width", "inf"});
    expect_input_error([] { check_box(Container{10, -1}, "here"); }, {"here", "height", "-1"});
    expect_input_error([&] { check_box(Container{10, nan}, "here"); }, {"here", "height", "nan"});
    expect_input_error([] { check_box(Container{10, kInf}, "here", false); }, {"here", "height", "inf"});
    expect_input_error([] { check_box(Container{1e308, 100}, "here"); }, {"here", "1e+308 x 100", "area overflows"});
    // An open top has no area to overflow.
    EXPECT_NO_THROW(check_box(Container{1e308, kInf}, "here"));
    Container c{10, 20};
    c.dimension = 3;
    c.depth = 0;
    expect_input_error([&] { check_box(c, "here"); }, {"here", "depth", "got 0"});
    c.depth = 1e200;
    c.width = 1e200;
    expect_input_error([&] { check_box(c, "here"); }, {"here", "volume overflows"});
    c.dimension = 4;
    expect_input_error([&] { check_box(c, "here"); }, {"here", "dimension must be 2 or 3, got 4"});
}

// ---------------------------------------------------------------- load_folder

TEST(LoadFolder, ReadsACsvFolderWithItsContactFile) {
    TempDir d;
    write_csv_folder(d, "\"eps\": 1e-06, ");
    const ContactGraph file = ContactGraph::build(three_discs(), 1e-6);
    io::write_contacts_mtx(d.file("contacts.mtx"), file);
    const LoadedFolder f = load_folder(d.path().string());
    EXPECT_EQ(f.packing.size(), 3u);
    EXPECT_EQ(f.packing.x, three_discs().x);
    EXPECT_EQ(f.packing.box.width, 10.0);
    EXPECT_EQ(f.packing.box.height, 8.0);
    EXPECT_TRUE(f.summary.present);
    EXPECT_TRUE(f.contacts_from_file);
    EXPECT_EQ(f.contacts_file, d.file("contacts.mtx"));
    EXPECT_EQ(f.particles_file, d.file("particles.csv"));
    EXPECT_EQ(f.graph.edges(), file.edges());
    EXPECT_EQ(f.eps, 1e-6);
}

TEST(LoadFolder, AFolderWithoutSummaryIsAnIncompleteRun) {
    TempDir d;
    io::write_particles_csv(d.file("particles.csv"), three_discs());
    expect_input_error([&] { (void)load_folder(d.path().string()); },
                       {d.path().string(), "no summary.json", "incomplete run"});
    expect_input_error([&] { (void)load_folder(d.file("absent")); }, {"absent", "is not a folder"});
    spit(d.file("plain"), "x");
    expect_input_error([&] { (void)load_folder(d.file("plain")); }, {"plain", "is not a folder"});
}

TEST(LoadFolder, TheBoxFromTheOptionsMakesItAPackingFromElsewhere) {
    TempDir d;
    io::write_particles_csv(d.file("particles.csv"), three_discs());
    FolderLoadOptions o;
    o.width = 12.0;
    const LoadedFolder open = load_folder(d.path().string(), o);
    EXPECT_FALSE(open.summary.present);
    EXPECT_EQ(open.packing.box.width, 12.0);
    EXPECT_FALSE(open.packing.box.has_lid()) << "no lid unless a height is given";
    EXPECT_EQ(open.eps, 1e-6 * 1.0) << "default eps: 1e-6 Rmin";
    EXPECT_FALSE(open.contacts_from_file);
    o.height = 9.0;
    const LoadedFolder closed = load_folder(d.path().string(), o);
    EXPECT_EQ(closed.packing.box.height, 9.0);
    // Options override a summary's box too.
    spit(d.file("summary.json"), summary_json("10", "8"));
    o.width = 20.0;
    o.height.reset();
    const LoadedFolder over = load_folder(d.path().string(), o);
    EXPECT_EQ(over.packing.box.width, 20.0);
    EXPECT_EQ(over.packing.box.height, 8.0);
    // And are checked like a summary's.
    o.width = -5.0;
    expect_input_error([&] { (void)load_folder(d.path().string(), o); }, {"width", "-5"});
    o.width = 1e308;
    o.height = 100.0;
    expect_input_error([&] { (void)load_folder(d.path().string(), o); }, {"area overflows"});
}

TEST(LoadFolder, ContactsFromTheGeometryUseTheSummarysEpsAndNeck) {
    TempDir d;
    write_csv_folder(d, "\"eps\": 0.001, \"neck\": 0.6, ");
    const LoadedFolder f = load_folder(d.path().string());
    EXPECT_FALSE(f.contacts_from_file);
    EXPECT_TRUE(f.contacts_file.empty());
    EXPECT_EQ(f.eps, 0.001);
    EXPECT_EQ(f.neck, 0.6);
    EXPECT_FALSE(has_edge(f.graph, 2, 0)) << "1.8 apart: no contact with the neck";
    EXPECT_TRUE(has_edge(f.graph, 2, 1));
    EXPECT_EQ(f.graph.edges(), ContactGraph::build(f.packing, 0.001, 0.6).edges());
    EXPECT_EQ(f.graph.coordination(), (std::vector<std::uint32_t>{0, 1, 1}));
    // The options override the summary's neck and eps.
    FolderLoadOptions o;
    o.neck = 0.0;
    o.eps = 0.0;
    const LoadedFolder hard = load_folder(d.path().string(), o);
    EXPECT_EQ(hard.eps, 0.0);
    EXPECT_EQ(hard.neck, 0.0);
    EXPECT_TRUE(has_edge(hard.graph, 2, 0));
    EXPECT_EQ(hard.graph.coordination(), (std::vector<std::uint32_t>{1, 1, 2}));
    EXPECT_EQ(hard.graph.edges(), ContactGraph::build(hard.packing, 0.0).edges());
    o.neck = 1.0;  // not below the smallest radius
    expect_input_error([&] { (void)load_folder(d.path().string(), o); }, {"neck", "1"});
    o.neck.reset();
    o.eps = -1.0;
    expect_input_error([&] { (void)load_folder(d.path().string(), o); }, {"eps", "-1"});
}

TEST(LoadFolder, ContactsFromGeometryOnRequestIgnoreTheFile) {
    TempDir d;
    write_csv_folder(d, "\"eps\": 0.001, \"neck\": 0.6, ");
    io::write_contacts_mtx(d.file("contacts.mtx"), ContactGraph(3, {{1, 0}}));  // not the geometry's
    EXPECT_EQ(load_folder(d.path().string()).graph.edges(), (std::vector<Edge>{{1, 0}}));
    FolderLoadOptions o;
    o.contacts_from_geometry = true;
    const LoadedFolder f = load_folder(d.path().string(), o);
    EXPECT_FALSE(f.contacts_from_file);
    EXPECT_EQ(f.graph.edges(), ContactGraph::build(f.packing, 0.001, 0.6).edges());
}

TEST(LoadFolder, ReadsNpyParticlesAndContacts) {
    TempDir d;
    const Packing p = three_discs();
    io::write_particles_npy(d.file("particles.npy"), p);
    spit(d.file("summary.json"), summary_json("10", "8", "\"eps\": 1e-06, "));
    const LoadedFolder geometry = load_folder(d.path().string());
    EXPECT_EQ(geometry.particles_file, d.file("particles.npy"));
    EXPECT_EQ(geometry.packing.y, p.y);
    EXPECT_FALSE(geometry.contacts_from_file);
    const ContactGraph g(3, {{1, 0}, {3, 0}, {3, 1}, {3, 2}, {4, 0}});
    io::write_contacts_npy(d.file("contacts.npy"), g);
    const LoadedFolder f = load_folder(d.path().string());
    EXPECT_TRUE(f.contacts_from_file);
    EXPECT_EQ(f.contacts_file, d.file("contacts.npy"));
    EXPECT_EQ(f.graph.edges(), g.edges());
    // Beside a CSV folder's files, particles.csv and contacts.mtx are read.
    io::write_particles_csv(d.file("particles.csv"), p);
    io::write_contacts_mtx(d.file("contacts.mtx"), ContactGraph(3, {{4, 0}}));
    const LoadedFolder both = load_folder(d.path().string());
    EXPECT_EQ(both.particles_file, d.file("particles.csv"));
    EXPECT_EQ(both.graph.edges(), (std::vector<Edge>{{4, 0}}));
}

TEST(LoadFolder, RefusesContactFilesThatDoNotFitTheParticles) {
    TempDir d;
    write_csv_folder(d);
    io::write_contacts_mtx(d.file("contacts.mtx"), ContactGraph(4, {{1, 0}}));
    expect_input_error([&] { (void)load_folder(d.path().string()); },
                       {"contacts.mtx has 4 particle nodes", "particles.csv 3 particles"});
    fs::remove(d.file("contacts.mtx"));
    // contacts.npy has no node count of its own: an index past the three
    // discs' last node (7, the lid) shows a file of another packing (here
    // the lid of five discs, 9).
    io::write_contacts_npy(d.file("contacts.npy"), ContactGraph(5, {{1, 0}, {8, 0}}));
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"contacts.npy", "(9, 1)", "1..7"});
    // A wall-wall pair in the Matrix Market file (node 7 = lid, 6 = right wall
    // of three discs) is refused on reading, naming its line.
    spit(d.file("contacts.mtx"),
         "%%MatrixMarket matrix coordinate pattern symmetric\n7 7 2\n2 1\n7 6\n");
    expect_input_error([&] { (void)load_folder(d.path().string()); },
                       {"contacts.mtx line 4", "(7, 6)", "joins two walls"});
}

TEST(LoadFolder, RefusesParticlesThatTheSummaryDoesNotDescribe) {
    TempDir d;
    io::write_particles_csv(d.file("particles.csv"), three_discs());
    spit(d.file("summary.json"), summary_json("10", "8", "", "\"n\": 3, "));
    EXPECT_EQ(load_folder(d.path().string()).summary.n, 3u);
    spit(d.file("summary.json"), summary_json("10", "8", "", "\"n\": 4, "));
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"particles.csv", "3 particles", "n = 4"});
    for (const char* n : {"-1", "2.5", "1e+300"}) {
        spit(d.file("summary.json"), summary_json("10", "8", "", std::string("\"n\": ") + n + ", "));
        expect_input_error([&] { (void)load_folder(d.path().string()); }, {"summary.json", "n must be", n});
    }
    // The radii must lie in the summary's rmin..rmax (here all are 1).
    spit(d.file("summary.json"), summary_json("10", "8", "\"rmin\": 1, \"rmax\": 1, "));
    EXPECT_NO_THROW((void)load_folder(d.path().string()));
    spit(d.file("summary.json"), summary_json("10", "8", "\"rmin\": 2, \"rmax\": 3, "));
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"particles.csv", "radii 1..1", "2..3"});
    spit(d.file("summary.json"), summary_json("10", "8", "\"rmin\": 2, \"rmax\": 1, "));
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"summary.json", "rmax", "1"});
}

TEST(LoadFolder, RefusesMissingParticles) {
    TempDir d;
    spit(d.file("summary.json"), summary_json("10", "8"));
    expect_input_error([&] { (void)load_folder(d.path().string()); },
                       {"neither particles.csv nor particles.npy"});
    spit(d.file("particles.csv"), "id,x,y,r\n1,nan,1,1\n");
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"particles.csv line 2", "finite"});
    spit(d.file("particles.csv"), "id,x,y,r\n1,1,1,-1\n");
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"particles.csv line 2", "radius"});
}

TEST(LoadFolder, RefusesAParticleWhollyOutsideTheBox) {
    TempDir d;
    spit(d.file("summary.json"), summary_json("10", "8"));
    struct Case {
        const char* row;
        const char* where;
    };
    for (const Case& c : {Case{"2,12,1,1", "(12, 1)"}, Case{"2,-1.5,1,1", "(-1.5, 1)"}, Case{"2,5,-3,1", "(5, -3)"},
                          Case{"2,5,9.5,1", "(5, 9.5)"}}) {
        SCOPED_TRACE(c.row);
        spit(d.file("particles.csv"), std::string("id,x,y,r\n1,1,1,1\n") + c.row + "\n");
        expect_input_error([&] { (void)load_folder(d.path().string()); },
                           {"particles.csv", "particle 2", c.where, "wholly outside the box 10 x 8"});
    }
    // Crossing a wall is validate's business ("inside"), not bad input.
    spit(d.file("particles.csv"), "id,x,y,r\n1,1,1,1\n2,10.5,1,1\n3,5,8.5,1\n");
    EXPECT_NO_THROW((void)load_folder(d.path().string()));
    // With an open top nothing is above the box.
    spit(d.file("summary.json"), summary_json("10", "null"));
    spit(d.file("particles.csv"), "id,x,y,r\n1,1,1,1\n2,5,1e300,1\n");
    EXPECT_NO_THROW((void)load_folder(d.path().string()));
    // A radius so large that x + r overflows.
    spit(d.file("particles.csv"), "id,x,y,r\n1,1,1,1.7e308\n2,1.7e308,1,1.7e308\n");
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"particle 2", "beyond the largest number"});
}

TEST(LoadFolder, RefusesABadSummary) {
    TempDir d;
    io::write_particles_csv(d.file("particles.csv"), three_discs());
    spit(d.file("summary.json"), summary_json("-5", "100"));
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"summary.json", "width", "-5"});
    spit(d.file("summary.json"), summary_json("1e308", "100"));
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"summary.json", "area overflows"});
    spit(d.file("summary.json"), "{\"parameters\": ");
    expect_input_error([&] { (void)load_folder(d.path().string()); }, {"summary.json"});
}

TEST(LoadFolder, ThreeDimensionalFolders) {
    // Three spheres on the floor of a 10 x 10 box, the first two touching,
    // the first touching the left wall (x = 0) and the front wall (y = 0).
    Packing p;
    p.box = Container{10, 8, 10, 3};
    p.push_back(1, 1, 1, 1);
    p.push_back(3, 1, 1, 1);
    p.push_back(7, 5, 1, 1);
    TempDir d;
    io::write_particles_csv(d.file("particles.csv"), p);
    spit(d.file("summary.json"), summary_json("10", "8", "\"depth\": 10, ", "\"dimension\": 3, "));
    const LoadedFolder f = load_folder(d.path().string());
    EXPECT_EQ(f.packing.dimension(), 3);
    EXPECT_EQ(f.packing.z, (std::vector<double>{1, 1, 1}));
    EXPECT_EQ(f.graph.dimension(), 3);
    EXPECT_EQ(f.graph.nodes(), 9u);
    EXPECT_TRUE(has_edge(f.graph, 1, 0));
    EXPECT_FALSE(has_edge(f.graph, 2, 1));
    EXPECT_TRUE(has_edge(f.graph, f.graph.wall_node(Wall::Left), 0));
    EXPECT_TRUE(has_edge(f.graph, f.graph.wall_node(Wall::Front), 0));
    EXPECT_TRUE(has_edge(f.graph, f.graph.wall_node(Wall::Front), 1));
    EXPECT_EQ(f.graph.wall_contacts()[static_cast<std::size_t>(Wall::Floor)], 3u);

    // The particles' dimension must agree with summary.json's.
    TempDir d2;
    io::write_particles_csv(d2.file("particles.csv"), three_discs());
    spit(d2.file("summary.json"), summary_json("10", "8", "\"depth\": 10, ", "\"dimension\": 3, "));
    expect_input_error([&] { (void)load_folder(d2.path().string()); }, {"holds discs (2D)", "dimension 3"});
    // A sphere outside the box along y.
    p.y[2] = 12;
    TempDir d3;
    io::write_particles_csv(d3.file("particles.csv"), p);
    spit(d3.file("summary.json"), summary_json("10", "8", "\"depth\": 10, ", "\"dimension\": 3, "));
    expect_input_error([&] { (void)load_folder(d3.path().string()); }, {"particle 3", "wholly outside"});
}
