// Packings made elsewhere (docs/foreign-packings.md): the defect report on
// packings with defects placed by hand (overlapping pairs, coincident
// centres, particles outside the box; 2D, 3D, periodic), the extended XYZ and
// LAMMPS dump readers, the one loader for folders and bare files, and every
// reading command run on them through the real program, including a
// 1324-disc drop_roll-like packing with 63 deliberate overlaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pourpack/defects.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/foreign.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"
#include "pourpack/validate.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace pourpack;
using pourpack::testing::expect_input_error;
using pourpack::testing::slurp;
using pourpack::testing::spit;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct TempDir : pourpack::testing::TempDir {
    TempDir() : pourpack::testing::TempDir("foreign") {}
};

pourpack::testing::CliResult run(const std::string& args) { return pourpack::testing::run_cli("foreign", args); }

/// Seven discs in a 20 x 10 box with known defects:
///   1 (3, 3) r 2 and 2 (6, 3) r 2: D = 3, overlap 1;
///   3 and 4 both at (12, 3) r 2: coincident, overlap 4 (the worst);
///   5 (19.5, 5) r 1: 0.5 past the right wall (the worst outside);
///   6 (10, 8) r 1: clean;
///   7 (1, 9.25) r 1: 0.25 past the lid (touches the left wall exactly).
Packing defective_2d() {
    Packing p;
    p.box = Container{20.0, 10.0};
    p.push_back(3, 3, 2);
    p.push_back(6, 3, 2);
    p.push_back(12, 3, 2);
    p.push_back(12, 3, 2);
    p.push_back(19.5, 5, 1);
    p.push_back(10, 8, 1);
    p.push_back(1, 9.25, 1);
    return p;
}

/// The 1324 discs of a drop_roll-like packing in 512 x 512: r = 6.5 on a
/// square grid of pitch 13 (every neighbour touching), 39 to a row, and 63 of
/// them moved left by 0.10, 0.11, ..., 0.72 so that each overlaps its left
/// neighbour by that much (k even: column 5, k odd: column 25, row k / 2):
/// the worst is k = 62, disc 31 * 39 + 5 + 1 = 1215 on disc 1214, by 0.72.
Packing drop_roll_like() {
    Packing p;
    p.box = Container{512.0, 512.0};
    for (int i = 0; i < 1324; ++i) {
        const int row = i / 39, col = i % 39;
        double x = 6.5 + 13.0 * col;
        for (int k = 0; k < 63; ++k)
            if (row == k / 2 && col == (k % 2 == 0 ? 5 : 25)) x -= 0.10 + 0.01 * k;
        p.push_back(x, 6.5 + 13.0 * row, 6.5);
    }
    return p;
}

void write_csv(const std::string& path, const Packing& p) { io::write_particles_csv(path, p); }

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

// ---------------------------------------------------------------- the defect report

TEST(Defects, HandPlacedDiscsAreCountedWithTheirWorstValues) {
    const Packing p = defective_2d();
    const DefectReport d = find_defects(p);
    EXPECT_EQ(d.particles, 7u);
    EXPECT_EQ(d.overlapping_pairs, 2u);  // 1-2 and 3-4
    EXPECT_DOUBLE_EQ(d.worst_overlap, 4.0);
    EXPECT_EQ(d.worst_pair[0], 2u);  // discs 3 and 4, 0-based
    EXPECT_EQ(d.worst_pair[1], 3u);
    EXPECT_EQ(d.coincident_pairs, 1u);
    EXPECT_EQ(d.first_coincident[0], 2u);
    EXPECT_EQ(d.first_coincident[1], 3u);
    EXPECT_EQ(d.outside, 2u);  // 5 (right wall) and 7 (lid)
    EXPECT_DOUBLE_EQ(d.worst_outside, 0.5);
    EXPECT_EQ(d.worst_outside_particle, 4u);
    EXPECT_EQ(d.worst_outside_wall, "right wall");
    EXPECT_TRUE(d.any());
    const std::string text = describe(d);
    EXPECT_NE(text.find("2 overlapping pairs (worst 4 between discs 3 and 4)"), std::string::npos) << text;
    EXPECT_NE(text.find("1 pair with coincident centres (first 3 and 4)"), std::string::npos) << text;
    EXPECT_NE(text.find("2 discs outside the box (worst 5, 0.5 past the right wall)"), std::string::npos) << text;
    // Named by the file's ids when it has them.
    EXPECT_NE(describe(d, {10, 20, 30, 40, 50, 60, 70}).find("between discs 30 and 40"), std::string::npos);
}

TEST(Defects, AnOpenTopHasNoLidToCrossAndTouchingIsNotOverlapping) {
    Packing p = defective_2d();
    p.box.height = kInf;
    const DefectReport open = find_defects(p);
    EXPECT_EQ(open.outside, 1u);  // disc 7 no longer crosses anything
    // Exactly touching discs (D = 4 = 2 + 2), and a disc exactly on the wall.
    Packing q;
    q.box = Container{20.0, 10.0};
    q.push_back(2, 2, 2);
    q.push_back(6, 2, 2);
    const DefectReport clean = find_defects(q);
    EXPECT_FALSE(clean.any());
    EXPECT_EQ(describe(clean), "no overlapping pairs, no coincident centres, no discs outside the box");
    // Overlapping by a hair more than the tolerance (1e-9 Rmax) counts.
    q.x[1] = 6.0 - 1e-6;
    EXPECT_EQ(find_defects(q).overlapping_pairs, 1u);
    EXPECT_NEAR(find_defects(q).worst_overlap, 1e-6, 1e-12);
}

TEST(Defects, SpheresInThreeDimensions) {
    Packing p;
    p.box = Container{10.0, 10.0, 10.0, 3};
    p.push_back(2, 2, 2, 1);      // 1, overlaps 2 by 1
    p.push_back(3, 2, 2, 1);      // 2
    p.push_back(5, 5, 5, 1);      // 3, overlaps 4 by 1.5 (the worst)
    p.push_back(5, 5, 5.5, 1);    // 4
    p.push_back(9.8, 5, 5, 0.5);  // 5, 0.3 past the right wall
    p.push_back(5, 0.1, 8, 0.5);  // 6, 0.4 past the front wall (the worst)
    const DefectReport d = find_defects(p);
    EXPECT_EQ(d.dimension, 3);
    EXPECT_EQ(d.overlapping_pairs, 2u);
    EXPECT_DOUBLE_EQ(d.worst_overlap, 1.5);
    EXPECT_EQ(d.worst_pair[0], 2u);
    EXPECT_EQ(d.worst_pair[1], 3u);
    EXPECT_EQ(d.coincident_pairs, 0u);
    EXPECT_EQ(d.outside, 2u);
    EXPECT_NEAR(d.worst_outside, 0.4, 1e-12);
    EXPECT_EQ(d.worst_outside_particle, 5u);
    EXPECT_EQ(d.worst_outside_wall, "front wall");
    EXPECT_NE(describe(d).find("2 overlapping pairs (worst 1.5 between spheres 3 and 4)"), std::string::npos);
}

TEST(Defects, PeriodicSidesUseTheMinimumImage) {
    Packing p;
    p.box = Container{20.0, 10.0};
    p.box.periodic = true;
    p.push_back(0.5, 5, 1);   // 0.9 apart through the boundary: overlap 1.1
    p.push_back(19.6, 5, 1);
    p.push_back(10, 5, 1);
    const DefectReport d = find_defects(p);
    EXPECT_EQ(d.overlapping_pairs, 1u);
    EXPECT_NEAR(d.worst_overlap, 1.1, 1e-12);
    EXPECT_EQ(d.outside, 0u);  // no side walls
    p.x[2] = 20.5;             // a centre outside [0, L)
    EXPECT_EQ(find_defects(p).outside, 1u);
    EXPECT_NEAR(find_defects(p).worst_outside, 0.5, 1e-12);
}

TEST(Defects, TheDropRollLikePackingHasItsSixtyThreeOverlaps) {
    const DefectReport d = find_defects(drop_roll_like());
    EXPECT_EQ(d.particles, 1324u);
    EXPECT_EQ(d.overlapping_pairs, 63u);
    EXPECT_NEAR(d.worst_overlap, 0.72, 1e-9);
    EXPECT_EQ(d.worst_pair[0] + 1, 1214u);
    EXPECT_EQ(d.worst_pair[1] + 1, 1215u);
    EXPECT_EQ(d.outside, 0u);
}

TEST(Validate, WithoutAPlacementOrderStabilityIsNotCheckedRatherThanFailed) {
    // A disc floating in mid-box: unstable for a packing of pourpack's.
    Packing p;
    p.box = Container{20.0, 10.0};
    p.push_back(10, 5, 1);
    p.push_back(3, 1, 1);
    const ContactGraph g = ContactGraph::build(p, 1e-6);
    ValidationOptions o;
    o.eps = 1e-6;
    auto check = [](const ValidationReport& r, const std::string& name) {
        for (const auto& c : r.checks)
            if (c.name == name) return c;
        ADD_FAILURE() << "no check " << name;
        return ValidationReport::Check{};
    };
    const ValidationReport ours = validate(p, g, o);
    EXPECT_EQ(check(ours, "stable").failures, 1u);
    EXPECT_TRUE(check(ours, "stable").not_checked.empty());
    EXPECT_FALSE(ours.ok());
    o.placement_order = false;
    o.matrix_from_file = false;
    const ValidationReport foreign = validate(p, g, o);
    EXPECT_EQ(check(foreign, "stable").failures, 0u);
    EXPECT_EQ(check(foreign, "stable").not_checked, "no placement order");
    EXPECT_FALSE(check(foreign, "matrix").not_checked.empty());
    EXPECT_TRUE(foreign.ok());
    // What still applies still fails: an overlap.
    p.x[1] = 9.5;
    p.y[1] = 5;
    EXPECT_EQ(check(validate(p, ContactGraph::build(p, 1e-6), o), "overlap").failures, 1u);
}

// ---------------------------------------------------------------- extended XYZ

TEST(ExtXyz, ReadsOvitoColumnsInAnyOrderWithTheLatticeAndOrigin) {
    TempDir d;
    spit(d.file("a.xyz"),
         "3\n"
         "Lattice=\"20 0 0 0 10 0 0 0 1\" Origin=\"-10 -5 0\" "
         "Properties=species:S:1:radius:R:1:pos:R:3:id:I:1 pbc=\"F F F\" Time=0 note=\"two words\"\n"
         "A 2 -7 -2 0 3\n"
         "B 2 -4 -2 0 1\n"
         "C 1 5 0 0 2\n");
    const io::ForeignParticles f = io::read_extxyz(d.file("a.xyz"));
    ASSERT_EQ(f.packing.size(), 3u);
    EXPECT_EQ(f.packing.dimension(), 2);  // every z is 0
    EXPECT_EQ(f.ids, (std::vector<std::uint64_t>{1, 2, 3}));
    // Sorted by id, shifted by the origin.
    EXPECT_EQ(f.packing.x, (std::vector<double>{6, 15, 3}));
    EXPECT_EQ(f.packing.y, (std::vector<double>{3, 5, 3}));
    EXPECT_EQ(f.packing.r, (std::vector<double>{2, 1, 2}));
    ASSERT_TRUE(f.box);
    EXPECT_EQ(f.box->width, 20.0);
    EXPECT_EQ(f.box->height, 10.0);
    EXPECT_FALSE(f.box->periodic);
    EXPECT_EQ(f.box_source, "Lattice");
}

TEST(ExtXyz, SpheresPeriodicSidesAPlainXyzAndFrames) {
    TempDir d;
    spit(d.file("s.extxyz"),
         "2\nLattice=\"10 0 0 0 8 0 0 0 6\" Properties=pos:R:3:diameter:R:1 pbc=\"T T F\"\n"
         "1 2 3 2\n"
         "11.5 -1 4 1\n");
    const io::ForeignParticles s = io::read_extxyz(d.file("s.extxyz"));
    EXPECT_EQ(s.packing.dimension(), 3);
    EXPECT_TRUE(s.ids.empty());
    EXPECT_EQ(s.packing.r, (std::vector<double>{1, 0.5}));
    ASSERT_TRUE(s.box);
    EXPECT_EQ(s.box->width, 10.0);
    EXPECT_EQ(s.box->depth, 8.0);
    EXPECT_EQ(s.box->height, 6.0);
    EXPECT_TRUE(s.box->periodic);
    // The loader wraps the centres into the periodic box.
    const LoadedFolder l = load_packing(d.file("s.extxyz"));
    EXPECT_DOUBLE_EQ(l.packing.x[1], 1.5);
    EXPECT_DOUBLE_EQ(l.packing.y[1], 7.0);
    EXPECT_TRUE(l.foreign);

    // Periodic along gravity: the box must come from the options.
    spit(d.file("g.xyz"), "1\nLattice=\"10 0 0 0 8 0 0 0 1\" Properties=pos:R:3:radius:R:1 pbc=\"T T T\"\n5 4 0 1\n");
    const io::ForeignParticles g = io::read_extxyz(d.file("g.xyz"));
    EXPECT_FALSE(g.box);
    EXPECT_NE(g.box_problem.find("axis of gravity"), std::string::npos);
    expect_input_error([&] { (void)load_packing(d.file("g.xyz")); }, {"g.xyz", "gravity", "--width"});
    FolderLoadOptions o;
    o.width = 10;
    o.height = 8;
    EXPECT_EQ(load_packing(d.file("g.xyz"), o).packing.box.height, 8.0);

    // A plain XYZ: species x y z radius; no box.
    spit(d.file("plain.xyz"), "2\njust a comment\nC 1 1 0 0.5\nC 2 1 0 0.5\n");
    const io::ForeignParticles plain = io::read_extxyz(d.file("plain.xyz"));
    EXPECT_EQ(plain.packing.dimension(), 2);
    EXPECT_EQ(plain.packing.x, (std::vector<double>{1, 2}));
    EXPECT_FALSE(plain.box);
    expect_input_error([&] { (void)load_packing(d.file("plain.xyz")); }, {"plain.xyz", "gives no box", "--width"});

    // Two frames: the second on request.
    spit(d.file("two.xyz"), "1\nProperties=pos:R:2:radius:R:1\n1 1 1\n\n1\nProperties=pos:R:2:radius:R:1\n2 2 1\n");
    io::ForeignReadOptions second;
    second.frame = 2;
    EXPECT_EQ(io::read_extxyz(d.file("two.xyz")).packing.x[0], 1.0);
    EXPECT_EQ(io::read_extxyz(d.file("two.xyz"), second).packing.x[0], 2.0);
    second.frame = 3;
    expect_input_error([&] { (void)io::read_extxyz(d.file("two.xyz"), second); }, {"two.xyz", "2 frames", "frame 3"});
}

TEST(ExtXyz, MalformedFilesNameTheLineAndTheValue) {
    TempDir d;
    struct Case {
        std::string text, needle;
    };
    const std::string props = "Properties=id:I:1:pos:R:3:radius:R:1";
    const std::vector<Case> cases = {
        {"", "line 1"},
        {"x\n", "particle count"},
        {"2\n" + props + "\n1 0 0 0 1\n", "line 4"},                           // one particle short
        {"1\n" + props + "\n1 0 nan 0 1\n", "not finite"},
        {"1\n" + props + "\n1 0 abc 0 1\n", "'abc'"},
        {"1\n" + props + "\n1 0 0 0 -1\n", "not positive"},
        {"1\n" + props + "\n1 0 0 0\n", "expected 5 columns"},
        {"1\nProperties=id:I:1:pos:R:3\n1 0 0 0\n", "no radius"},
        {"1\nProperties=id:I:1:pos:R\n1 0 0 0\n", "triples"},
        {"1\nProperties=pos:Q:3:radius:R:1\n0 0 0 1\n", "type"},
        {"1\nLattice=\"1 0 0 0 1 0 0 0 1 " + props + "\n1 0 0 0 1\n", "never closed"},
        {"1\nLattice=\"10 1 0 0 10 0 0 0 1\" " + props + "\n1 0 0 0 1\n", "triclinic"},
        {"1\nLattice=\"10 0 0\" " + props + "\n1 0 0 0 1\n", "9 numbers"},
        {"1\nLattice=\"10 0 0 0 10 0 0 0 1\" " + props + " pbc=\"T X F\"\n1 0 0 0 1\n", "'X'"},
        {"2\n" + props + "\n1 0 0 0 1\n1 5 0 0 1\n", "id 1 is given to two"},
        {"99999999999999999999\n" + props + "\n", "particle count"},
        {"1000000000000\n" + props + "\n1 0 0 0 1\n", "1000000000000 is more than 4294967296"},
        {"1000000\n" + props + "\n1 0 0 0 1\n", "line 4: the file ends after 1 particles, the count says 1000000"},
        {"1\na comment\nC 1 1 1\n", "expected 5 columns (species x y z radius"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        spit(d.file("bad.xyz"), c.text);
        expect_input_error([&] { (void)io::read_extxyz(d.file("bad.xyz")); }, {"bad.xyz", c.needle});
    }
}

// ---------------------------------------------------------------- LAMMPS dump

TEST(LammpsDump, ReadsColumnsInAnyOrderTheBoxAndTheFrameAskedFor) {
    TempDir d;
    const std::string frame1 =
        "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp ff ff\n-10 10\n-5 5\n-0.5 0.5\n"
        "ITEM: ATOMS id type radius x y z\n"
        "3 1 2 -7 -2 0\n"
        "1 1 2 -4 -2 0\n"
        "2 1 1 9.5 0 0\n";
    const std::string frame2 =
        "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 4\n0 4\n0 4\n"
        "ITEM: UNITS\nlj\n"
        "ITEM: ATOMS xs ys zs diameter id\n"
        "0.25 0.25 0.25 1 7\n"
        "0.75 0.75 0.5 1 5\n";
    spit(d.file("run.lammpstrj"), frame1 + frame2);
    const io::ForeignParticles f = io::read_lammps_dump(d.file("run.lammpstrj"));
    EXPECT_EQ(f.packing.dimension(), 2);
    EXPECT_EQ(f.ids, (std::vector<std::uint64_t>{1, 2, 3}));
    EXPECT_EQ(f.packing.x, (std::vector<double>{6, 19.5, 3}));
    EXPECT_EQ(f.packing.y, (std::vector<double>{3, 5, 3}));
    ASSERT_TRUE(f.box);
    EXPECT_TRUE(f.box->periodic);
    EXPECT_EQ(f.box->width, 20.0);
    EXPECT_EQ(f.box->height, 10.0);
    EXPECT_EQ(f.box_source, "BOX BOUNDS");

    io::ForeignReadOptions second;
    second.frame = 2;
    const io::ForeignParticles g = io::read_lammps_dump(d.file("run.lammpstrj"), second);
    EXPECT_EQ(g.frame, 2u);
    EXPECT_EQ(g.packing.dimension(), 3);
    EXPECT_EQ(g.ids, (std::vector<std::uint64_t>{5, 7}));
    EXPECT_EQ(g.packing.x, (std::vector<double>{3, 1}));  // scaled by the 4-wide box
    EXPECT_EQ(g.packing.z, (std::vector<double>{2, 1}));
    EXPECT_EQ(g.packing.r, (std::vector<double>{0.5, 0.5}));
    EXPECT_FALSE(g.box->periodic);
    second.frame = 5;
    expect_input_error([&] { (void)io::read_lammps_dump(d.file("run.lammpstrj"), second); },
                       {"run.lammpstrj", "2 frames", "frame 5"});
    // --dim 3 on a flat frame keeps z as given.
    io::ForeignReadOptions three;
    three.dimension = 3;
    EXPECT_EQ(io::read_lammps_dump(d.file("run.lammpstrj"), three).packing.dimension(), 3);
}

TEST(LammpsDump, MalformedDumpsNameTheLineAndTheValue) {
    TempDir d;
    const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n";
    const std::string box = "ITEM: BOX BOUNDS ff ff ff\n0 10\n0 10\n0 10\n";
    struct Case {
        std::string text, needle;
    };
    const std::vector<Case> cases = {
        {"", "empty file"},
        {"hello\n", "not a LAMMPS dump"},
        {head + "ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 10 0\n0 10 0\n0 10 0\n", "triclinic"},
        {head + "ITEM: BOX BOUNDS pp pp pp\n0 10 1\n0 10 0\n0 10 0\n", "triclinic"},
        {head + "ITEM: BOX BOUNDS pp pp pp\n0 10\n5 1\n0 10\n", "yhi '1' is not above ylo '5'"},
        {head + "ITEM: BOX BOUNDS pq ff ff\n0 10\n0 10\n0 10\n", "'pq'"},
        {head + box + "ITEM: ATOMS id x y z\n1 1 1 1\n", "no radius"},
        {head + box + "ITEM: ATOMS id z radius\n1 1 1\n", "lacks the x or y"},
        {head + box + "ITEM: ATOMS id x y z radius\n1 1 1 1\n", "line 10: expected 5 columns"},
        {head + box + "ITEM: ATOMS id x y z radius\n1 1 1 1 0\n", "radius '0' is not positive"},
        {head + box + "ITEM: ATOMS id x y z radius\n1 1 inf 1 1\n", "not finite"},
        {head + box + "ITEM: ATOMS id x y z radius\n", "line 10: the file ends after 0 atoms"},
        {"ITEM: TIMESTEP\n0\nITEM: ATOMS id x y radius\n", "before ITEM: NUMBER OF ATOMS"},
        {head + "ITEM: ATOMS id xs ys radius\n1 0.5 0.5 1\n", "need ITEM: BOX BOUNDS"},
        {"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n-3\n", "number of atoms '-3'"},
        {"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n100000000000\nITEM: ATOMS x y radius\n1 1 1\n",
         "100000000000 is more than 4294967296"},
        {"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1000000\nITEM: ATOMS x y radius\n1 1 1\n",
         "line 7: the file ends after 1 atoms, the count says 1000000"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        spit(d.file("bad.dump"), c.text);
        expect_input_error([&] { (void)io::read_lammps_dump(d.file("bad.dump")); }, {"bad.dump", c.needle});
    }
    // A box periodic along some side axes only is the options' to give.
    spit(d.file("mixed.dump"), head + "ITEM: BOX BOUNDS pp ff ff\n0 10\n0 10\n0 10\nITEM: ATOMS x y z radius\n1 2 3 1\n");
    fs::rename(d.file("mixed.dump"), d.file("flat.dump"));
    EXPECT_TRUE(load_packing(d.file("flat.dump")).packing.box.periodic);  // 2D: x is the only side axis
    spit(d.file("mixed.dump"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff ff\n0 10\n0 10\n0 10\n"
                               "ITEM: ATOMS x y z radius\n1 2 3 1\n5 5 5 1\n");
    expect_input_error([&] { (void)load_packing(d.file("mixed.dump")); }, {"mixed.dump", "periodic along x only", "--width"});
}

// ---------------------------------------------------------------- the one loader

TEST(LoadPacking, RecognisesEveryFormatByExtensionOrContents) {
    TempDir d;
    Packing p = defective_2d();
    write_csv(d.file("p.csv"), p);
    io::write_particles_npy(d.file("p.npy"), p);
    spit(d.file("p.xyz"), "1\nProperties=pos:R:2:radius:R:1\n1 1 1\n");
    spit(d.file("p.dump"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS x y radius\n1 1 1\n");
    fs::copy_file(d.file("p.csv"), d.file("noext1"));
    fs::copy_file(d.file("p.npy"), d.file("noext2"));
    fs::copy_file(d.file("p.xyz"), d.file("noext3"));
    fs::copy_file(d.file("p.dump"), d.file("noext4"));
    using F = io::ParticleFileFormat;
    EXPECT_EQ(io::particle_file_format(d.file("p.csv")), F::Csv);
    EXPECT_EQ(io::particle_file_format(d.file("p.npy")), F::Npy);
    EXPECT_EQ(io::particle_file_format(d.file("p.xyz")), F::ExtXyz);
    EXPECT_EQ(io::particle_file_format(d.file("p.dump")), F::LammpsDump);
    EXPECT_EQ(io::particle_file_format(d.file("noext1")), F::Csv);
    EXPECT_EQ(io::particle_file_format(d.file("noext2")), F::Npy);
    EXPECT_EQ(io::particle_file_format(d.file("noext3")), F::ExtXyz);
    EXPECT_EQ(io::particle_file_format(d.file("noext4")), F::LammpsDump);
    spit(d.file("what.txt"), "hello\n");
    expect_input_error([&] { (void)io::particle_file_format(d.file("what.txt")); }, {"what.txt", "not a packing"});

    FolderLoadOptions o;
    o.width = 20;
    o.height = 10;
    for (const char* name : {"p.csv", "p.npy", "noext1", "noext2"}) {
        SCOPED_TRACE(name);
        const LoadedFolder l = load_packing(d.file(name), o);
        EXPECT_TRUE(l.foreign);
        EXPECT_FALSE(l.contacts_from_file);
        EXPECT_EQ(l.packing.x, p.x);
        EXPECT_EQ(l.packing.box.width, 20.0);
        EXPECT_EQ(l.box_source, "the options");
        // The contacts from the geometry: 1-2, 3-4 overlap; 7 touches the left wall and crosses the lid.
        EXPECT_EQ(l.graph.coordination()[0], 1u);
        EXPECT_EQ(l.graph.coordination()[2], 1u);
    }
    expect_input_error([&] { (void)load_packing(d.file("p.csv")); }, {"p.csv", "--width and --height"});
    expect_input_error([&] { (void)load_packing(d.file("nothing.csv")); }, {"nothing.csv", "neither a folder nor a file"});
    o.frame = 2;
    expect_input_error([&] { (void)load_packing(d.file("p.csv"), o); }, {"--frame 2", "one frame"});
    o.frame = 1;
    o.dimension = 3;
    expect_input_error([&] { (void)load_packing(d.file("p.csv"), o); }, {"p.csv", "discs (2D)", "--dim 3"});
    // A folder without summary.json is still an incomplete run unless the box is given.
    fs::create_directories(d.path() / "f");
    write_csv((d.path() / "f" / "particles.csv").string(), p);
    expect_input_error([&] { (void)load_packing((d.path() / "f").string()); }, {"incomplete run"});
    FolderLoadOptions box;
    box.width = 20;
    box.height = 10;
    const LoadedFolder folder = load_packing((d.path() / "f").string(), box);
    EXPECT_TRUE(folder.foreign);
    EXPECT_EQ(folder.packing.size(), 7u);
    // A particle wholly outside the box means the box is wrong.
    box.width = 5;
    expect_input_error([&] { (void)load_packing(d.file("p.csv"), box); }, {"p.csv", "wholly outside the box 5 x 10"});
}

// ---------------------------------------------------------------- every reading command

TEST(ForeignCli, EveryReadingCommandTakesASummarylessFolderAndABareFile) {
    TempDir d;
    const fs::path folder = d.path() / "defective";
    fs::create_directories(folder);
    write_csv((folder / "particles.csv").string(), defective_2d());
    const std::string box = " --width 20 --height 10";

    // analyze: the warning first, then the table; analysis.json has "defects".
    const auto an = run("analyze " + folder.string() + box);
    ASSERT_EQ(an.status, 0) << an.err;
    EXPECT_EQ(first_line(an.out).rfind("warning: ", 0), 0u) << an.out;
    EXPECT_NE(first_line(an.out).find("2 overlapping pairs (worst 4 between discs 3 and 4)"), std::string::npos) << an.out;
    EXPECT_NE(an.out.find("\ndiscs "), std::string::npos) << an.out;
    const auto j = nlohmann::json::parse(slurp(folder / "analysis.json"));
    ASSERT_TRUE(j.contains("defects"));
    EXPECT_EQ(j["defects"]["overlapping_pairs"], 2);
    EXPECT_EQ(j["defects"]["worst_overlap"], 4.0);
    EXPECT_EQ(j["defects"]["worst_pair"], nlohmann::json::array({3, 4}));
    EXPECT_EQ(j["defects"]["coincident_pairs"], 1);
    EXPECT_EQ(j["defects"]["outside"], 2);
    EXPECT_EQ(j["defects"]["worst_outside"], 0.5);
    EXPECT_EQ(j["defects"]["worst_outside_particle"], 5);
    EXPECT_EQ(j["defects"]["source"]["box_from"], "--width/--height");
    // --json keeps stdout pure JSON: the warning goes to stderr.
    const auto js = run("analyze --json " + folder.string() + box);
    ASSERT_EQ(js.status, 0) << js.err;
    EXPECT_EQ(nlohmann::json::parse(js.out)["defects"], j["defects"]);
    EXPECT_NE(js.err.find("warning: "), std::string::npos);

    // validate: inside and overlap fail, stable and matrix are not checked.
    const auto va = run("validate " + folder.string() + box);
    EXPECT_EQ(va.status, 1) << va.out << va.err;
    EXPECT_NE(va.out.find("FAIL  inside: 2 failures"), std::string::npos) << va.out;
    EXPECT_NE(va.out.find("FAIL  overlap: 2 failures"), std::string::npos) << va.out;
    EXPECT_NE(va.out.find("--    stable: not checked (no placement order)"), std::string::npos) << va.out;
    EXPECT_NE(va.out.find("--    matrix: not checked"), std::string::npos) << va.out;

    // The same packing as a bare extended XYZ file, its box from the Lattice.
    std::string xyz = "7\nLattice=\"20 0 0 0 10 0 0 0 1\" Properties=id:I:1:pos:R:3:radius:R:1\n";
    const Packing p = defective_2d();
    for (std::size_t i = 0; i < p.size(); ++i) {
        char row[128];
        std::snprintf(row, sizeof row, "%zu %.17g %.17g 0 %.17g\n", i + 1, p.x[i], p.y[i], p.r[i]);
        xyz += row;
    }
    const std::string file = (d.path() / "defective.xyz").string();
    spit(file, xyz);
    const auto an2 = run("analyze " + file);
    ASSERT_EQ(an2.status, 0) << an2.err;
    // The same findings, said of the file.
    auto findings = [](const std::string& line) { return line.substr(line.find("): ")); };
    EXPECT_EQ(findings(first_line(an2.out)), findings(first_line(an.out))) << an2.out;
    EXPECT_NE(first_line(an2.out).find("extended XYZ, 7 discs in 20 x 10, box from Lattice"), std::string::npos)
        << an2.out;
    EXPECT_EQ(nlohmann::json::parse(slurp(file + ".analysis.json"))["coordination_all"], j["coordination_all"]);
    const auto va2 = run("validate " + file);
    EXPECT_EQ(va2.status, 1);
    EXPECT_NE(va2.out.find("FAIL  overlap: 2 failures"), std::string::npos) << va2.out;

    // render, plot and percolate, on the folder and on the file.
    for (const std::string& in : {folder.string() + box, file}) {
        SCOPED_TRACE(in);
        const fs::path png = d.path() / "pic.png";
        fs::remove(png);
        const auto re = run("render " + in + " --contacts --out " + png.string());
        EXPECT_EQ(re.status, 0) << re.err;
        EXPECT_TRUE(fs::exists(png));
        EXPECT_NE(re.err.find("warning: "), std::string::npos) << re.err;
        const fs::path svg = d.path() / "radius.svg";
        fs::remove(svg);
        const auto pl = run("plot " + in + " --what radius --out " + svg.string());
        EXPECT_EQ(pl.status, 0) << pl.err;
        EXPECT_TRUE(fs::exists(svg));
        const fs::path out = d.path() / "perc";
        fs::remove_all(out);
        const auto pe = run("percolate " + in + " --runs 3 --out " + out.string());
        EXPECT_EQ(pe.status, 0) << pe.err;
        EXPECT_TRUE(fs::exists(out / "percolation.json"));
        EXPECT_EQ(nlohmann::json::parse(slurp(out / "percolation.json"))["discs"], 7);
    }
}

TEST(ForeignCli, AThreeDimensionalDumpWithAPeriodicBox) {
    TempDir d;
    // Four spheres of radius 1 in a periodic 10 x 10 x 10 box, origin at -5:
    // 1 and 2 (at x = 0.75 and 9.5 once shifted) overlap by 0.75 through the
    // x boundary.
    const std::string dump =
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS pp pp ff\n-5 5\n-5 5\n-5 5\n"
        "ITEM: ATOMS id type x y z radius\n"
        "1 1 -4.25 0 -4 1\n"
        "2 1 4.5 0 -4 1\n"
        "3 1 0 0 -4 1\n"
        "4 1 0 0 -2 1\n";
    const std::string file = (d.path() / "spheres.dump").string();
    spit(file, dump);
    const auto an = run("analyze " + file);
    ASSERT_EQ(an.status, 0) << an.err;
    EXPECT_NE(first_line(an.out).find("4 spheres in 10 x 10 x 10 periodic, box from BOX BOUNDS"), std::string::npos)
        << an.out;
    EXPECT_NE(first_line(an.out).find("1 overlapping pair (worst 0.75 between spheres 1 and 2)"), std::string::npos)
        << an.out;
    const auto va = run("validate " + file);
    EXPECT_EQ(va.status, 1) << va.out;
    EXPECT_NE(va.out.find("FAIL  overlap: 1 failures"), std::string::npos) << va.out;
    EXPECT_NE(va.out.find("ok    inside"), std::string::npos) << va.out;
    // Without the overlap it validates (what applies).
    std::string fixed = dump;
    fixed.replace(fixed.find("-4.25"), 5, "-3.5");
    spit(file, fixed);
    const auto ok = run("validate " + file);
    EXPECT_EQ(ok.status, 0) << ok.out;
    EXPECT_NE(ok.out.find("no overlapping pairs"), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("--    stable: not checked (no placement order)"), std::string::npos) << ok.out;
}

TEST(ForeignCli, TheDropRollLikePackingIsAnalysedWithAWarningAndValidatedForWhatApplies) {
    TempDir d;
    const fs::path folder = d.path() / "drop_roll";
    fs::create_directories(folder);
    write_csv((folder / "particles.csv").string(), drop_roll_like());
    const auto an = run("analyze --width 512 --height 512 " + folder.string());
    ASSERT_EQ(an.status, 0) << an.err;
    EXPECT_EQ(first_line(an.out).rfind("warning: ", 0), 0u) << an.out;
    EXPECT_NE(first_line(an.out).find("1324 discs in 512 x 512"), std::string::npos) << an.out;
    EXPECT_NE(first_line(an.out).find("63 overlapping pairs (worst 0.72 between discs 1214 and 1215)"),
              std::string::npos)
        << an.out;
    const auto j = nlohmann::json::parse(slurp(folder / "analysis.json"));
    EXPECT_EQ(j["defects"]["overlapping_pairs"], 63);
    EXPECT_EQ(j["n"], 1324);
    const auto va = run("validate --width 512 --height 512 " + folder.string());
    EXPECT_EQ(va.status, 1);
    EXPECT_NE(va.out.find("FAIL  overlap: 63 failures"), std::string::npos) << va.out;
    EXPECT_NE(va.out.find("ok    inside"), std::string::npos) << va.out;
    const auto re = run("render --width 512 --height 512 " + folder.string() + " --out " + (d.path() / "p.png").string());
    EXPECT_EQ(re.status, 0) << re.err;
}

TEST(ForeignCli, BadInputExitsTwoWithOneLineAndWritesNothing) {
    TempDir d;
    const std::string csv = (d.path() / "p.csv").string();
    write_csv(csv, defective_2d());
    spit((d.path() / "tri.dump").string(),
         "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS xy xz yz pp pp ff\n0 10 1\n0 10 0\n0 10 0\n"
         "ITEM: ATOMS x y z radius\n1 1 1 1\n");
    spit((d.path() / "bad.xyz").string(), "1\nProperties=pos:R:2:radius:R:1\n1 oops 1\n");
    const fs::path out = d.path() / "p.csv.analysis.json";
    pourpack::testing::expect_bad_cli_cases(
        "foreign", "analyze", "",
        {{csv, "--width and --height"},
         {csv + " --width 20 --height 10 --dim 4", "--dim"},
         {csv + " --width 20 --height 10 --frame 0", "--frame"},
         {csv + " --width 20 --height 10 --frame 2", "one frame"},
         {csv + " --height 10", "--height without --width"},
         {csv + " --width -3 --height 10", "-3"},
         {csv + " --width 20 --height 10 --eps -1", "--eps"},
         {(d.path() / "tri.dump").string(), "triclinic"},
         {(d.path() / "bad.xyz").string(), "line 3"},
         {(d.path() / "none.xyz").string(), "neither a folder nor a file"}},
        out);
    const fs::path png = d.path() / "never.png";
    pourpack::testing::expect_bad_cli_cases("foreign", "render", "--out " + png.string(),
                                            {{csv, "--width"}, {(d.path() / "bad.xyz").string(), "oops"}}, png);
    pourpack::testing::expect_bad_cli_cases("foreign", "validate", "", {{csv, "--width"}}, out);
    const fs::path perc = d.path() / "perc";
    pourpack::testing::expect_bad_cli_cases("foreign", "percolate", "--out " + perc.string(),
                                            {{csv, "--width"}, {(d.path() / "tri.dump").string(), "triclinic"}}, perc);
}

namespace {

TEST(ForeignCli, TwoHundredThousandParticlesAtOnePointAreRefusedFast) {
    // Coincident particles would make the neighbour search quadratic (2e10
    // pairs): the crowded cell is refused at once, with one line, exit 2.
    TempDir d;
    std::string text = "id,x,y,r\n";
    for (int i = 1; i <= 200000; ++i) text += std::to_string(i) + ",50,50,1\n";
    const std::string csv = (d.path() / "point.csv").string();
    spit(csv, text);
    // (Refused at once: the quadratic search would run for hours and hit
    // ctest's timeout; the time is not asserted.)
    for (const char* command : {"analyze", "validate", "render"}) {
        const std::string extra = std::string(command) == "render" ? " --out " + (d.path() / "p.png").string() : "";
        const auto r = run(std::string(command) + " " + csv + " --width 100 --height 100" + extra);
        EXPECT_EQ(r.status, 2) << command << ": " << r.err;
        EXPECT_NE(r.err.find("pourpack: contacts: 200000 discs crowd at (50, 50): "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("coincident or massively overlapping particles"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_FALSE(fs::exists(csv + ".analysis.json"));
    EXPECT_FALSE(fs::exists(d.path() / "p.png"));
}

}  // namespace
