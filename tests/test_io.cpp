// File formats of SPEC section 3: exact bytes, bitwise round trips, strict
// rejection of malformed input (with the line number), and the temporary-file
// + rename discipline of every writer.

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/write_17g.hpp"
#include "pourpack/error.hpp"
#include "test_support.hpp"
#include "pourpack/io.hpp"
#include "pourpack/random.hpp"

namespace fs = std::filesystem;
using namespace pourpack;

namespace {

struct TempDir : pourpack::testing::TempDir {
    TempDir() : pourpack::testing::TempDir("io") {}
};
using pourpack::testing::expect_input_error;
using pourpack::testing::same_bits;
using pourpack::testing::slurp;
using pourpack::testing::spit;

Packing tiny_packing() {
    Packing p;
    p.box = Container{10.0, 8.0};
    p.push_back(1.0, 1.0, 1.0);
    p.push_back(3.0, 1.0, 1.0);
    p.push_back(2.0, 1.0 + std::sqrt(3.0), 1.0);
    p.push_back(0.1, 511.99999999999994, 2.5);
    return p;
}

// Disc 1-2, disc 3 on 1 and 2, floor under 1 and 2, left wall at 1.
ContactGraph tiny_graph() {
    return ContactGraph(4, {{1, 0}, {2, 0}, {2, 1}, {4, 0}, {4, 1}, {5, 0}});
}

}  // namespace

// ---------------------------------------------------------------- particles.csv

TEST(ParticlesCsv, ExactBytes) {
    TempDir dir;
    const std::string path = dir.file("particles.csv");
    io::write_particles_csv(path, tiny_packing());
    EXPECT_EQ(slurp(path),
              "id,x,y,r\n"
              "1,1,1,1\n"
              "2,3,1,1\n"
              "3,2,2.7320508075688772,1\n"
              "4,0.10000000000000001,511.99999999999994,2.5\n");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"particles.csv"});
}

TEST(ParticlesCsv, EmptyPackingIsHeaderOnly) {
    TempDir dir;
    const std::string path = dir.file("particles.csv");
    io::write_particles_csv(path, Packing{});
    EXPECT_EQ(slurp(path), "id,x,y,r\n");
    Packing back = tiny_packing();
    io::read_particles_csv(path, back);
    EXPECT_EQ(back.size(), 0u);
    EXPECT_TRUE(back.x.empty());
    EXPECT_TRUE(back.y.empty());
}

TEST(ParticlesCsv, RoundTripIsBitwise) {
    const std::vector<double> awkward = {0.1,
                                         1e-300,
                                         511.99999999999994,
                                         -0.0,
                                         0.0,
                                         1.0 / 3.0,
                                         2.0 / 3.0,
                                         std::nextafter(1.0, 2.0),
                                         std::nextafter(1.0, 0.0),
                                         std::numeric_limits<double>::denorm_min(),
                                         std::numeric_limits<double>::min(),
                                         std::numeric_limits<double>::max(),
                                         -std::numeric_limits<double>::max(),
                                         123456789012345678.0,
                                         9007199254740993.0,
                                         -7.0e-17,
                                         std::sqrt(2.0)};
    Packing p;
    for (std::size_t i = 0; i < awkward.size(); ++i) {
        const double a = awkward[i];
        const double b = awkward[(i + 5) % awkward.size()];
        const double r = std::fabs(awkward[(i + 3) % awkward.size()]);
        p.push_back(a, b, r > 0.0 ? r : 0.1);
    }
    TempDir dir;
    const std::string path = dir.file("particles.csv");
    io::write_particles_csv(path, p);
    Packing back;
    back.box = Container{3.0, 4.0};
    io::read_particles_csv(path, back);
    EXPECT_TRUE(same_bits(back.x, p.x));
    EXPECT_TRUE(same_bits(back.y, p.y));
    EXPECT_TRUE(same_bits(back.r, p.r));
    // The container is left as given.
    EXPECT_EQ(back.box.width, 3.0);
    EXPECT_EQ(back.box.height, 4.0);
}

// Many rows of random bit patterns: exercises the writer's buffer flushes and
// the reader's block boundaries, and is byte-identical when written again.
TEST(ParticlesCsv, RoundTripManyRandomValues) {
    SplitMix64 rng(42);
    auto random_double = [&](bool positive) {
        for (;;) {
            double v = std::bit_cast<double>(rng.next());
            if (!std::isfinite(v)) continue;
            if (positive) v = std::fabs(v);
            if (positive && v == 0.0) continue;
            return v;
        }
    };
    Packing p;
    const std::size_t n = 60000;
    p.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (i % 2 == 0)
            p.push_back(random_double(false), random_double(false), random_double(true));
        else
            p.push_back(512.0 * rng.uniform(), 512.0 * rng.uniform(), 3.0 + 4.0 * rng.uniform());
    }
    TempDir dir;
    const std::string path = dir.file("particles.csv");
    io::write_particles_csv(path, p);
    Packing back;
    io::read_particles_csv(path, back);
    ASSERT_EQ(back.size(), n);
    EXPECT_TRUE(same_bits(back.x, p.x));
    EXPECT_TRUE(same_bits(back.y, p.y));
    EXPECT_TRUE(same_bits(back.r, p.r));
    const std::string again = dir.file("again.csv");
    io::write_particles_csv(again, back);
    EXPECT_EQ(slurp(path), slurp(again));
}

TEST(ParticlesCsv, ToleratesCrlfAndMissingFinalNewline) {
    TempDir dir;
    const std::string path = dir.file("particles.csv");
    spit(path, "id,x,y,r\r\n1,1,2,0.5\r\n2,3,4,0.25");
    Packing back;
    io::read_particles_csv(path, back);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back.x[1], 3.0);
    EXPECT_EQ(back.y[1], 4.0);
    EXPECT_EQ(back.r[1], 0.25);
}

TEST(ParticlesCsv, MissingFileThrows) {
    TempDir dir;
    const std::string path = dir.file("nope.csv");
    Packing back;
    expect_input_error([&] { io::read_particles_csv(path, back); }, {"nope.csv"});
}

struct MalformedCase {
    const char* name;
    const char* text;
    int line;
    const char* hint;  // a word the message must contain
};

class ParticlesCsvMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(ParticlesCsvMalformed, ThrowsWithLineNumber) {
    const MalformedCase& c = GetParam();
    TempDir dir;
    const std::string path = dir.file("particles.csv");
    spit(path, c.text);
    Packing back;
    expect_input_error([&] { io::read_particles_csv(path, back); },
                       {"particles.csv line " + std::to_string(c.line) + ":", c.hint});
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ParticlesCsvMalformed,
    ::testing::Values(MalformedCase{"empty_file", "", 1, "header"},
                      MalformedCase{"wrong_header", "id,x,y,radius\n1,1,1,1\n", 1, "header"},
                      MalformedCase{"header_with_spaces", "id, x, y, r\n1,1,1,1\n", 1, "header"},
                      MalformedCase{"id_starts_at_zero", "id,x,y,r\n0,1,1,1\n", 2, "id"},
                      MalformedCase{"id_skips", "id,x,y,r\n1,1,1,1\n3,1,1,1\n", 3, "id"},
                      MalformedCase{"id_repeats", "id,x,y,r\n1,1,1,1\n1,1,1,1\n", 3, "id"},
                      MalformedCase{"id_not_integer", "id,x,y,r\n1.0,1,1,1\n", 2, "id"},
                      MalformedCase{"id_negative", "id,x,y,r\n-1,1,1,1\n", 2, "id"},
                      MalformedCase{"non_numeric_x", "id,x,y,r\n1,1,1,1\n2,abc,1,1\n", 3, "x"},
                      MalformedCase{"trailing_garbage", "id,x,y,r\n1,1,1.5q,1\n", 2, "y"},
                      MalformedCase{"leading_space", "id,x,y,r\n1, 1,1,1\n", 2, "x"},
                      MalformedCase{"empty_field", "id,x,y,r\n1,1,,1\n", 2, "y"},
                      MalformedCase{"nan", "id,x,y,r\n1,nan,1,1\n", 2, "finite"},
                      MalformedCase{"inf", "id,x,y,r\n1,1,inf,1\n", 2, "finite"},
                      MalformedCase{"infinite_radius", "id,x,y,r\n1,1,1,-inf\n", 2, "finite"},
                      MalformedCase{"overflow", "id,x,y,r\n1,1e400,1,1\n", 2, "x"},
                      MalformedCase{"zero_radius", "id,x,y,r\n1,1,1,1\n2,1,1,0\n", 3, "radius"},
                      MalformedCase{"negative_radius", "id,x,y,r\n1,1,1,-2\n", 2, "radius"},
                      MalformedCase{"missing_column", "id,x,y,r\n1,1,1\n", 2, "columns"},
                      MalformedCase{"extra_column", "id,x,y,r\n1,1,1,1,1\n", 2, "columns"},
                      MalformedCase{"trailing_comma", "id,x,y,r\n1,1,1,1,\n", 2, "columns"},
                      MalformedCase{"empty_line", "id,x,y,r\n1,1,1,1\n\n2,1,1,1\n", 3, "empty"},
                      MalformedCase{"blank_line_at_end", "id,x,y,r\n1,1,1,1\n\n", 3, "empty"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------- contacts.mtx

TEST(ContactsMtx, ExactBytes) {
    TempDir dir;
    const std::string path = dir.file("contacts.mtx");
    io::write_contacts_mtx(path, tiny_graph());
    EXPECT_EQ(slurp(path),
              "%%MatrixMarket matrix coordinate pattern symmetric\n"
              "% pourpack: 4 discs, nodes 5..8 = floor,left,right,lid\n"
              "8 8 6\n"
              "2 1\n"
              "3 1\n"
              "3 2\n"
              "5 1\n"
              "5 2\n"
              "6 1\n");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"contacts.mtx"});
}

TEST(ContactsMtx, EmptyGraph) {
    TempDir dir;
    const std::string path = dir.file("contacts.mtx");
    io::write_contacts_mtx(path, ContactGraph(0, {}));
    EXPECT_EQ(slurp(path),
              "%%MatrixMarket matrix coordinate pattern symmetric\n"
              "% pourpack: 0 discs, nodes 1..4 = floor,left,right,lid\n"
              "4 4 0\n");
    const ContactGraph back = io::read_contacts_mtx(path);
    EXPECT_EQ(back.discs(), 0u);
    EXPECT_TRUE(back.edges().empty());
}

TEST(ContactsMtx, RoundTrip) {
    // A random graph with every kind of node.
    SplitMix64 rng(7);
    const std::uint32_t n = 5000;
    std::vector<Edge> edges;
    for (std::uint32_t i = 1; i < n; ++i) {
        const int k = static_cast<int>(rng.next() % 4);
        for (int t = 0; t < k; ++t) edges.push_back({i, static_cast<std::uint32_t>(rng.next() % i)});
    }
    for (std::uint32_t w = 0; w < 4; ++w)
        for (std::uint32_t t = 0; t < 50; ++t) edges.push_back({n + w, static_cast<std::uint32_t>(rng.next() % n)});
    std::sort(edges.begin(), edges.end(),
              [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const ContactGraph g(n, edges);
    TempDir dir;
    const std::string path = dir.file("contacts.mtx");
    io::write_contacts_mtx(path, g);
    const ContactGraph back = io::read_contacts_mtx(path);
    EXPECT_EQ(back.discs(), n);
    EXPECT_EQ(back.edges(), g.edges());
}

TEST(ContactsMtx, ReadsGeneralAndValuedFiles) {
    TempDir dir;
    const std::string path = dir.file("m.mtx");
    const std::vector<Edge> expected = {{1, 0}, {2, 0}, {5, 1}};
    // general pattern: both triangles, folded together, upper entries too.
    spit(path,
         "%%MatrixMarket matrix coordinate pattern general\n"
         "% a comment\n"
         "%another\n"
         "\n"
         "6 6 5\n"
         "1 2\n2 1\n3 1\n2  6\n\t6\t2 \n");
    ContactGraph g = io::read_contacts_mtx(path);
    EXPECT_EQ(g.discs(), 2u);
    EXPECT_EQ(g.edges(), expected);
    // integer symmetric, zeros skipped.
    spit(path,
         "%%MatrixMarket matrix coordinate integer symmetric\n"
         "6 6 5\n"
         "2 1 1\n3 1 7\n4 3 0\n6 2 -1\n5 1 0\n");
    g = io::read_contacts_mtx(path);
    EXPECT_EQ(g.edges(), expected);
    // real general, case-insensitive banner, zeros skipped, unsorted input.
    spit(path,
         "%%matrixmarket MATRIX Coordinate REAL General\n"
         "6 6 6\n"
         "6 2 0.5\n2 6 1e-3\n3 1 2.5\n1 2 -1\n4 1 0.0\n5 4 -0\n");
    g = io::read_contacts_mtx(path);
    EXPECT_EQ(g.edges(), expected);
}

TEST(ContactsMtx, DuplicatesAreMerged) {
    TempDir dir;
    const std::string path = dir.file("m.mtx");
    spit(path,
         "%%MatrixMarket matrix coordinate pattern symmetric\n"
         "7 7 4\n"
         "5 1\n2 1\n5 1\n3 2\n");
    const ContactGraph g = io::read_contacts_mtx(path);
    EXPECT_EQ(g.discs(), 3u);
    EXPECT_EQ(g.edges(), (std::vector<Edge>{{1, 0}, {2, 1}, {4, 0}}));
}

TEST(ContactsMtx, MissingFileThrows) {
    TempDir dir;
    expect_input_error([&] { io::read_contacts_mtx(dir.file("absent.mtx")); }, {"absent.mtx"});
}

class ContactsMtxMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(ContactsMtxMalformed, ThrowsWithLineNumber) {
    const MalformedCase& c = GetParam();
    TempDir dir;
    const std::string path = dir.file("contacts.mtx");
    spit(path, c.text);
    expect_input_error([&] { io::read_contacts_mtx(path); },
                       {"contacts.mtx line " + std::to_string(c.line) + ":", c.hint});
}

#define MM_PATTERN "%%MatrixMarket matrix coordinate pattern symmetric\n"

INSTANTIATE_TEST_SUITE_P(
    Cases, ContactsMtxMalformed,
    ::testing::Values(
        MalformedCase{"empty_file", "", 1, "MatrixMarket"},
        MalformedCase{"no_banner", "6 6 1\n2 1\n", 1, "MatrixMarket"},
        MalformedCase{"array_format", "%%MatrixMarket matrix array real general\n6 6\n", 1, "coordinate"},
        MalformedCase{"complex_field", "%%MatrixMarket matrix coordinate complex general\n6 6 0\n", 1, "complex"},
        MalformedCase{"hermitian", "%%MatrixMarket matrix coordinate pattern hermitian\n6 6 0\n", 1, "hermitian"},
        MalformedCase{"short_banner", "%%MatrixMarket matrix coordinate pattern\n6 6 0\n", 1, "MatrixMarket"},
        MalformedCase{"no_size_line", MM_PATTERN "% only comments\n", 3, "size"},
        MalformedCase{"bad_size_line", MM_PATTERN "6 6\n", 2, "size"},
        MalformedCase{"non_square", MM_PATTERN "% c\n6 7 1\n2 1\n", 3, "square"},
        MalformedCase{"too_small", MM_PATTERN "3 3 0\n", 2, "4"},
        MalformedCase{"diagonal", MM_PATTERN "6 6 2\n2 1\n3 3\n", 4, "diagonal"},
        // 2 discs: nodes 3..6 are the walls; lid - right wall, either way round.
        MalformedCase{"wall_wall", MM_PATTERN "6 6 2\n2 1\n6 5\n", 4, "(6, 5) joins two walls"},
        MalformedCase{"wall_wall_upper", "%%MatrixMarket matrix coordinate pattern general\n6 6 1\n3 4\n", 3,
                      "joins two walls"},
        MalformedCase{"row_out_of_range", MM_PATTERN "6 6 2\n2 1\n7 1\n", 4, "range"},
        MalformedCase{"zero_index", MM_PATTERN "6 6 1\n2 0\n", 3, "range"},
        MalformedCase{"negative_index", MM_PATTERN "6 6 1\n2 -1\n", 3, "column"},
        MalformedCase{"non_numeric_index", MM_PATTERN "6 6 1\nx 1\n", 3, "row"},
        MalformedCase{"too_few_entries", MM_PATTERN "6 6 3\n2 1\n3 1\n", 5, "2 of 3"},
        MalformedCase{"too_many_entries", MM_PATTERN "6 6 1\n2 1\n3 1\n", 4, "more entries"},
        MalformedCase{"extra_token", MM_PATTERN "6 6 1\n2 1 1\n", 3, "row col"},
        MalformedCase{"missing_value", "%%MatrixMarket matrix coordinate real general\n6 6 1\n2 1\n", 3, "value"},
        MalformedCase{"bad_value", "%%MatrixMarket matrix coordinate integer general\n6 6 1\n2 1 1.5\n", 3,
                      "integer"},
        MalformedCase{"bad_real_value", "%%MatrixMarket matrix coordinate real general\n6 6 1\n2 1 one\n", 3,
                      "number"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------- connectivity.txt

TEST(ConnectivityTxt, ExactBytesWithoutRadiusColumn) {
    TempDir dir;
    const std::string path = dir.file("connectivity.txt");
    io::write_connectivity_txt(path, tiny_packing(), tiny_graph(), false);
    EXPECT_EQ(slurp(path),
              "0 1 1 0 1 1 0 0\n"
              "1 0 1 0 1 0 0 0\n"
              "1 1 0 0 0 0 0 0\n"
              "0 0 0 0 0 0 0 0\n"
              "1 1 0 0 0 0 0 0\n"
              "1 0 0 0 0 0 0 0\n"
              "0 0 0 0 0 0 0 0\n"
              "0 0 0 0 0 0 0 0\n");
}

TEST(ConnectivityTxt, ExactBytesWithRadiusColumn) {
    TempDir dir;
    const std::string path = dir.file("connectivity.txt");
    io::write_connectivity_txt(path, tiny_packing(), tiny_graph(), true);
    EXPECT_EQ(slurp(path),
              "0 1 1 0 1 1 0 0 1\n"
              "1 0 1 0 1 0 0 0 1\n"
              "1 1 0 0 0 0 0 0 1\n"
              "0 0 0 0 0 0 0 0 2.5\n"
              "1 1 0 0 0 0 0 0 0\n"
              "1 0 0 0 0 0 0 0 0\n"
              "0 0 0 0 0 0 0 0 0\n"
              "0 0 0 0 0 0 0 0 0\n");
}

TEST(ConnectivityTxt, EmptyPackingIsFourWallRows) {
    TempDir dir;
    const std::string path = dir.file("connectivity.txt");
    io::write_connectivity_txt(path, Packing{}, ContactGraph(0, {}), true);
    EXPECT_EQ(slurp(path), "0 0 0 0 0\n0 0 0 0 0\n0 0 0 0 0\n0 0 0 0 0\n");
}

// A random graph: the dense file is symmetric, has exactly the graph's
// entries, and the R column is bitwise R_i.
TEST(ConnectivityTxt, MatchesGraphAndRadii) {
    SplitMix64 rng(3);
    const std::uint32_t n = 300;
    Packing p;
    for (std::uint32_t i = 0; i < n; ++i) p.push_back(rng.uniform(), rng.uniform(), 3.0 + 4.0 * rng.uniform());
    std::vector<Edge> edges;
    for (std::uint32_t t = 0; t < 900; ++t) {
        const auto a = static_cast<std::uint32_t>(rng.next() % (n + 4));
        const auto b = static_cast<std::uint32_t>(rng.next() % (n + 4));
        if (a == b || (a >= n && b >= n)) continue;
        edges.push_back({std::max(a, b), std::min(a, b)});
    }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const ContactGraph g(n, edges);
    TempDir dir;
    const std::string path = dir.file("connectivity.txt");
    io::write_connectivity_txt(path, p, g, true);

    std::istringstream in(slurp(path));
    std::string line;
    std::vector<std::vector<int>> dense;
    std::vector<double> radius;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::vector<std::string> tokens;
        std::string t;
        while (row >> t) tokens.push_back(t);
        ASSERT_EQ(tokens.size(), n + 5u);
        std::vector<int> values;
        for (std::size_t j = 0; j < n + 4; ++j) {
            ASSERT_TRUE(tokens[j] == "0" || tokens[j] == "1") << tokens[j];
            values.push_back(tokens[j] == "1");
        }
        dense.push_back(values);
        radius.push_back(std::stod(tokens.back()));
    }
    ASSERT_EQ(dense.size(), n + 4u);
    std::size_t ones = 0;
    for (std::size_t i = 0; i < n + 4; ++i)
        for (std::size_t j = 0; j < n + 4; ++j) {
            EXPECT_EQ(dense[i][j], dense[j][i]);
            ones += static_cast<std::size_t>(dense[i][j]);
        }
    EXPECT_EQ(ones, 2 * edges.size());
    for (const Edge& e : edges) EXPECT_EQ(dense[e.row][e.col], 1);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(radius[i]), std::bit_cast<std::uint64_t>(p.r[i]));
    for (std::size_t w = 0; w < 4; ++w) EXPECT_EQ(radius[n + w], 0.0);
}

TEST(ConnectivityTxt, RejectsMismatchedPacking) {
    TempDir dir;
    EXPECT_THROW(io::write_connectivity_txt(dir.file("c.txt"), tiny_packing(), ContactGraph(3, {}), false),
                 std::invalid_argument);
    EXPECT_TRUE(dir.listing().empty());
}

// ---------------------------------------------------------------- atomic writes

// The parent of the target is a regular file: nothing can be created there,
// not even by root. Every writer throws InputError naming the path.
TEST(AtomicWrite, UnwritablePathThrowsAndLeavesNothing) {
    TempDir dir;
    const std::string blocker = dir.file("plain_file");
    spit(blocker, "x");
    const std::string target = blocker + "/out.csv";
    const std::vector<std::string> needles = {"cannot write '" + target + "'"};
    expect_input_error([&] { io::write_particles_csv(target, tiny_packing()); }, needles);
    expect_input_error([&] { io::write_contacts_mtx(target, tiny_graph()); }, needles);
    expect_input_error([&] { io::write_connectivity_txt(target, tiny_packing(), tiny_graph(), true); }, needles);
    expect_input_error([&] { io::write_text_file(target, "hello\n"); }, needles);
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"plain_file"});
    EXPECT_EQ(slurp(blocker), "x");
}

TEST(AtomicWrite, MissingFolderThrows) {
    TempDir dir;
    const std::string target = dir.file("no/such/folder/particles.csv");
    expect_input_error([&] { io::write_particles_csv(target, tiny_packing()); }, {"cannot write", target});
}

// The temporary file can be made but the rename fails (the target is a
// folder): the error names the target and the temporary file is gone.
TEST(AtomicWrite, FailedRenameRemovesTemporaryFile) {
    TempDir dir;
    const std::string target = dir.file("particles.csv");
    fs::create_directory(target);
    spit(target + "/keep", "k");
    expect_input_error([&] { io::write_particles_csv(target, tiny_packing()); }, {"cannot write '" + target + "'"});
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"particles.csv"});
    EXPECT_TRUE(fs::is_directory(target));
    EXPECT_EQ(slurp(target + "/keep"), "k");
}

TEST(AtomicWrite, WritesBesideTargetThenRenames) {
    TempDir dir;
    const std::string target = dir.file("out.txt");
    spit(target, "old contents\n");
    {
        io::detail::AtomicFile file(target);
        // Hidden beside the target (.NAME.tmp.PID), so that no reader or
        // glob of result files takes it for one.
        EXPECT_EQ(file.temp_path(), dir.file(".out.txt.tmp." + std::to_string(::getpid())));
        EXPECT_EQ(io::detail::temporary_path("a/b/particles.csv", 42), "a/b/.particles.csv.tmp.42");
        EXPECT_EQ(io::detail::temporary_path("summary.json", 7), ".summary.json.tmp.7");
        file.append("new ");
        file.put_uint(42);
        file.put(' ');
        file.put_double(0.1);
        file.put('\n');
        file.commit();
        // Until commit the target keeps its old contents (checked below with
        // a file that never commits); after it, the temporary name is gone.
        EXPECT_FALSE(fs::exists(file.temp_path()));
    }
    EXPECT_EQ(slurp(target), "new 42 0.10000000000000001\n");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicWrite, WithoutCommitTargetIsUntouchedAndTempRemoved) {
    TempDir dir;
    const std::string target = dir.file("out.txt");
    spit(target, "old contents\n");
    std::string temp;
    {
        io::detail::AtomicFile file(target, 64);  // tiny buffer: data reaches the disk
        temp = file.temp_path();
        for (int i = 0; i < 100; ++i) file.append("0123456789");
        EXPECT_TRUE(fs::exists(temp));
        EXPECT_EQ(slurp(target), "old contents\n");
    }
    EXPECT_FALSE(fs::exists(temp));
    EXPECT_EQ(slurp(target), "old contents\n");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicWrite, LargeAppendsAndSmallBuffers) {
    TempDir dir;
    const std::string target = dir.file("big.txt");
    std::string expected;
    {
        io::detail::AtomicFile file(target, 100);
        const std::string chunk(1000, 'a');  // larger than the buffer
        for (int i = 0; i < 50; ++i) {
            file.append(chunk);
            expected += chunk;
            file.put_double(1e-300 * i);
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.17g", 1e-300 * i);
            expected += buf;
            file.put('\n');
            expected += '\n';
        }
        file.commit();
    }
    EXPECT_EQ(slurp(target), expected);
}

// ---------------------------------------------------------------- text files

TEST(TextFile, RoundTrip) {
    TempDir dir;
    const std::string path = dir.file("summary.json");
    std::string text = "{\"a\": 1}\n";
    text.push_back('\0');
    text += "binary\r\n";
    io::write_text_file(path, text);
    EXPECT_EQ(io::read_text_file(path), text);
    io::write_text_file(path, "");
    EXPECT_EQ(io::read_text_file(path), "");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"summary.json"});
}

TEST(TextFile, ReadErrorsNameThePath) {
    TempDir dir;
    expect_input_error([&] { io::read_text_file(dir.file("missing.json")); }, {"cannot read", "missing.json"});
    expect_input_error([&] { io::read_text_file(dir.path().string()); }, {"cannot read"});
}

// ---------------------------------------------------------------- line reader

TEST(LineReader, LinesAcrossBlockBoundaries) {
    TempDir dir;
    const std::string path = dir.file("lines.txt");
    std::string text;
    std::vector<std::string> lines;
    for (int i = 0; i < 200; ++i) {
        std::string l(static_cast<std::size_t>(i * 7 % 150), static_cast<char>('a' + i % 26));
        lines.push_back(l);
        text += l + (i % 3 == 0 ? "\r\n" : "\n");
    }
    text += "last";
    lines.push_back("last");
    spit(path, text);
    io::detail::LineReader reader(path, 64);
    std::string_view line;
    std::size_t k = 0;
    while (reader.next(line)) {
        ASSERT_LT(k, lines.size());
        EXPECT_EQ(line, lines[k]) << "line " << k + 1;
        ++k;
        EXPECT_EQ(reader.line_number(), k);
    }
    EXPECT_EQ(k, lines.size());
    EXPECT_FALSE(reader.next(line));
}

// ---------------------------------------------------------------- %.17g and headers

// write_17g (the numbers of particles.csv) against the C library's printf
// over random bit patterns, numbers of the sizes packings have, integers,
// exact ties at the 17th digit and the neighbours of powers of ten.
TEST(Write17g, SameTextAsPrintf) {
    SplitMix64 g(17);
    std::size_t checked = 0, wrong = 0;
    auto check = [&](double v) {
        char want[64], got[64];
        std::snprintf(want, sizeof want, "%.17g", v);
        *io::detail::write_17g(got, v) = '\0';
        ++checked;
        if (std::string(want) != got && ++wrong <= 5) ADD_FAILURE() << std::hexfloat << v << ": " << want << " vs " << got;
    };
    for (int i = 0; i < 300000; ++i) {
        check(std::bit_cast<double>(g.next()));
        const double u = g.uniform();
        check(u * std::pow(10.0, static_cast<double>(g.next() % 26) - 6.0));
        check(-2000.0 * u);
        check(std::round(u * 1e6) / 1e3);
        check(static_cast<double>(g.next() % 100000000000000000ULL));
        check(static_cast<double>(1000000000000000ULL + g.next() % 3000000000000000ULL) + 0.25);  // a tie: even
        check(static_cast<double>(g.next() % 9007199254740992ULL) / 2251799813685248.0);
    }
    for (int e = -6; e <= 18; ++e) {
        double up = std::pow(10.0, e), down = up;
        for (int k = 0; k < 50; ++k, up = std::nextafter(up, 1e300), down = std::nextafter(down, 0.0)) check(up), check(down);
    }
    for (const double v : {0.0, -0.0, 1.0, 0.1, 0.5, 7.0, 1e-4, 1e-5, 1e16, 1e17, 99999999999999999.0, 5e-324,
                           1.7976931348623157e308, std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()})
        check(v);
    EXPECT_EQ(wrong, 0u) << "of " << checked;
    char buf[64];
    *io::detail::write_17g(buf, 0.1) = '\0';
    EXPECT_STREQ(buf, "0.10000000000000001");  // by hand: 0.1 is 0.1000000000000000055511151231257827...
    *io::detail::write_17g(buf, 1234567890123456.25) = '\0';
    EXPECT_STREQ(buf, "1234567890123456.2");  // the tie rounds to even
}

// AtomicFile::rewrite_head: a header rewritten in place, longer (the body
// moves up) and shorter (down), across more than one buffer of body.
TEST(AtomicFile, RewriteHeadMovesTheBody) {
    TempDir tmp;
    std::string body;
    for (int i = 0; i < 40000; ++i) body += std::to_string(i) + "\n";
    for (const std::string& head : {std::string("HEAD5"), std::string("H"), std::string("HEADER-LONGER-123\n")}) {
        const std::string path = tmp.file("f-" + std::to_string(head.size()));
        {
            io::detail::AtomicFile f(path, 4096);
            f.append("head5");
            f.append(body);
            f.rewrite_head(5, head);
            f.append("tail\n");
            f.commit();
        }
        EXPECT_EQ(slurp(path), head + body + "tail\n") << head;
    }
}
