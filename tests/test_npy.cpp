// NumPy .npy files: the header byte for byte as np.save writes it, the data
// bytes, bitwise round trips (across the writer's and reader's chunk
// boundaries), strict rejection of malformed files, the temporary-file +
// rename discipline, and, when a python3 with numpy is around, numpy itself
// loading our files, re-saving them identically and writing files we read.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "test_support.hpp"
#include "pourpack/npy.hpp"
#include "pourpack/random.hpp"

namespace fs = std::filesystem;
using namespace pourpack;

namespace {

struct TempDir : pourpack::testing::TempDir {
    TempDir() : pourpack::testing::TempDir("npy") {}
};
using pourpack::testing::expect_input_error;
using pourpack::testing::same_bits;
using pourpack::testing::slurp;
using pourpack::testing::spit;

// Little-endian encodings, written out byte by byte (independent of the
// writer's code path).
std::string le64(std::uint64_t v) {
    std::string s(8, '\0');
    for (int k = 0; k < 8; ++k) s[k] = static_cast<char>((v >> (8 * k)) & 0xFF);
    return s;
}
std::string le64(double v) { return le64(std::bit_cast<std::uint64_t>(v)); }
std::string le32(std::uint32_t v) {
    std::string s(4, '\0');
    for (int k = 0; k < 4; ++k) s[k] = static_cast<char>((v >> (8 * k)) & 0xFF);
    return s;
}

/// What numpy 1.24 writes before the data of np.save(np.zeros((3, 4))):
/// b"\x93NUMPY\x01\x00" + b"v\x00" (118) + the dict + 58 spaces + b"\n".
const std::string kHeader34 = std::string("\x93NUMPY\x01\x00\x76\x00", 10) +
                              "{'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }" + std::string(58, ' ') +
                              "\n";

Packing tiny_packing() {
    Packing p;
    p.box = Container{10.0, 8.0};
    p.push_back(1.0, 1.0, 1.0);
    p.push_back(3.0, 1.0, 1.0);
    p.push_back(2.0, 1.0 + std::sqrt(3.0), 1.0);
    return p;
}

// Disc 1-2, disc 3 on 1 and 2, floor under 1 and 2, left wall at 1.
ContactGraph tiny_graph() { return ContactGraph(3, {{1, 0}, {2, 0}, {2, 1}, {3, 0}, {3, 1}, {4, 0}}); }

/// n discs with awkward but valid values (subnormals, -0, huge and tiny).
Packing random_packing(std::size_t n, std::uint64_t seed) {
    Packing p;
    SplitMix64 rng(seed);
    for (std::size_t i = 0; i < n; ++i) {
        double x = rng.uniform() * 1e4 - 5e3;
        double y = rng.uniform() * 1e6;
        double r = 1e-3 + rng.uniform() * 7.0;
        switch (i % 97) {
            case 3: x = -0.0; break;
            case 5: x = std::numeric_limits<double>::denorm_min(); break;
            case 7: y = std::numeric_limits<double>::max(); break;
            case 11: r = std::numeric_limits<double>::min(); break;
            default: break;
        }
        p.push_back(x, y, r);
    }
    return p;
}

/// A sorted graph of n discs with about `per_disc` edges each, walls included.
ContactGraph random_graph(std::size_t n, std::size_t per_disc, std::uint64_t seed) {
    SplitMix64 rng(seed);
    std::vector<Edge> edges;
    for (std::uint32_t i = 1; i < n; ++i)
        for (std::size_t k = 0; k < per_disc; ++k)
            edges.push_back({i, static_cast<std::uint32_t>(rng.next() % i)});
    // Wall w touches disc w (when there is one).
    for (std::uint32_t w = 0; w < 4 && w < n; ++w) edges.push_back({static_cast<std::uint32_t>(n) + w, w});
    std::sort(edges.begin(), edges.end(),
              [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return ContactGraph(n, std::move(edges));
}

}  // namespace

// ---------------------------------------------------------------- header

TEST(NpyHeader, TinyArrayByteForByteAsNumpy) {
    const std::string h = io::npy_header("<f8", 3, 4);
    EXPECT_EQ(h, kHeader34);
}

// np.save's bytes for other shapes (taken from numpy 1.24's
// _write_array_header): the growth room shrinks as the first axis grows.
TEST(NpyHeader, LargerShapesAsNumpy) {
    EXPECT_EQ(io::npy_header("<f8", 12345678901ULL, 4),
              std::string("\x93NUMPY\x01\x00\x76\x00", 10) +
                  "{'descr': '<f8', 'fortran_order': False, 'shape': (12345678901, 4), }" + std::string(48, ' ') +
                  "\n");
    EXPECT_EQ(io::npy_header("<i4", 0, 2),
              std::string("\x93NUMPY\x01\x00\x76\x00", 10) +
                  "{'descr': '<i4', 'fortran_order': False, 'shape': (0, 2), }" + std::string(58, ' ') + "\n");
    // A long descr: here the growth room pushes the header from 128 to 192
    // bytes (numpy: header length 0xb6 = 182).
    std::string descr(51, 'a');
    descr[0] = '<';
    const std::string dict = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (5, 4), }";
    EXPECT_EQ(io::npy_header(descr, 5, 4),
              std::string("\x93NUMPY\x01\x00\xb6\x00", 10) + dict + std::string(192 - 10 - dict.size() - 1, ' ') + "\n");
}

TEST(NpyHeader, AlwaysAlignedTo64AndTerminated) {
    const std::uint64_t rows_list[] = {0, 1, 9, 10, 99999, 1ULL << 40, std::numeric_limits<std::uint64_t>::max()};
    for (const std::string descr : {"<f8", "<i4", "<u4", "|b1"})
        for (const std::uint64_t rows : rows_list)
            for (const std::uint64_t cols : {1ULL, 2ULL, 4ULL, 123456789ULL}) {
                const std::string h = io::npy_header(descr, rows, cols);
                SCOPED_TRACE(h);
                ASSERT_GE(h.size(), 64u);
                EXPECT_EQ(h.size() % 64, 0u);
                EXPECT_EQ(h.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
                const std::size_t len = static_cast<unsigned char>(h[8]) | static_cast<unsigned char>(h[9]) << 8;
                EXPECT_EQ(len + 10, h.size());
                EXPECT_EQ(h.back(), '\n');
                EXPECT_EQ(h.find('\n'), h.size() - 1);
                EXPECT_NE(h.find("'shape': (" + std::to_string(rows) + ", " + std::to_string(cols) + "), }"),
                          std::string::npos);
            }
    EXPECT_THROW(io::npy_header("<f8'", 1, 1), std::invalid_argument);
}

// ---------------------------------------------------------------- exact bytes

TEST(NpyParticles, ExactBytes) {
    TempDir dir;
    const std::string path = dir.file("particles.npy");
    const Packing p = tiny_packing();
    io::write_particles_npy(path, p);
    std::string expected = kHeader34;
    for (std::size_t i = 0; i < p.size(); ++i)
        expected += le64(static_cast<double>(i + 1)) + le64(p.x[i]) + le64(p.y[i]) + le64(p.r[i]);
    const std::string got = slurp(path);
    EXPECT_EQ(got.size(), 128u + 3 * 32);
    EXPECT_EQ(got, expected);
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"particles.npy"});
}

TEST(NpyContacts, ExactBytes) {
    TempDir dir;
    const std::string path = dir.file("contacts.npy");
    io::write_contacts_npy(path, tiny_graph());
    std::string expected = std::string("\x93NUMPY\x01\x00\x76\x00", 10) +
                           "{'descr': '<i4', 'fortran_order': False, 'shape': (6, 2), }" + std::string(58, ' ') +
                           "\n";
    // 1-based, as contacts.mtx: 2 1, 3 1, 3 2, 4 1 (floor = n+1 = 4), 4 2, 5 1 (left wall).
    for (const auto& [row, col] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{
             {2, 1}, {3, 1}, {3, 2}, {4, 1}, {4, 2}, {5, 1}})
        expected += le32(row) + le32(col);
    EXPECT_EQ(slurp(path), expected);
}

// ---------------------------------------------------------------- round trips

TEST(NpyParticles, RoundTripIsBitwise) {
    TempDir dir;
    const std::string path = dir.file("particles.npy");
    // 100003 rows: several 1 MiB chunks (32768 rows) and a ragged last one.
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{32768}, std::size_t{100003}}) {
        SCOPED_TRACE(n);
        const Packing p = random_packing(n, 42 + n);
        io::write_particles_npy(path, p);
        EXPECT_EQ(fs::file_size(path), 128u + 32u * n);
        Packing back;
        back.box = Container{3.0, 4.0};
        back.push_back(9, 9, 9);  // replaced, not appended to
        io::read_particles_npy(path, back);
        EXPECT_TRUE(same_bits(back.x, p.x));
        EXPECT_TRUE(same_bits(back.y, p.y));
        EXPECT_TRUE(same_bits(back.r, p.r));
        EXPECT_EQ(back.box.width, 3.0);  // the container is left as given
    }
}

TEST(NpyContacts, RoundTripOfARealPacking) {
    TempDir dir;
    DepositionOptions o;
    o.box = Container{512.0, 512.0};
    o.radii = RadiusDistribution::uniform(3.0, 7.0);
    Deposition d(o);
    d.compute();
    const ContactGraph g = ContactGraph::build(d.packing(), 3e-6);
    ASSERT_GT(g.edges().size(), 1000u);
    io::write_particles_npy(dir.file("p.npy"), d.packing());
    io::write_contacts_npy(dir.file("c.npy"), g);
    Packing p;
    io::read_particles_npy(dir.file("p.npy"), p);
    EXPECT_TRUE(same_bits(p.x, d.packing().x));
    EXPECT_TRUE(same_bits(p.r, d.packing().r));
    const ContactGraph back = io::read_contacts_npy(dir.file("c.npy"), p.size());
    EXPECT_EQ(back.discs(), g.discs());
    EXPECT_EQ(back.edges(), g.edges());
    EXPECT_EQ(back.wall_contacts(), g.wall_contacts());
}

TEST(NpyContacts, RoundTripAcrossChunks) {
    TempDir dir;
    const std::string path = dir.file("contacts.npy");
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{70000}}) {
        SCOPED_TRACE(n);
        const ContactGraph g = random_graph(n, 3, n + 1);  // 70000 discs: ~210000 edges, > 131072 a chunk
        io::write_contacts_npy(path, g);
        EXPECT_EQ(fs::file_size(path), 128u + 8u * g.edges().size());
        const ContactGraph back = io::read_contacts_npy(path, n);
        EXPECT_EQ(back.discs(), n);
        EXPECT_EQ(back.edges(), g.edges());
    }
}

// Unsigned indices are accepted, and pairs out of order or repeated come
// back sorted and unique (as from read_contacts_mtx).
TEST(NpyContacts, ReadsUnsignedUnsortedWithDuplicates) {
    TempDir dir;
    const std::string path = dir.file("c.npy");
    spit(path, io::npy_header("<u4", 4, 2) + le32(5) + le32(1) + le32(2) + le32(1) + le32(5) + le32(1) + le32(3) +
                   le32(2));
    const ContactGraph g = io::read_contacts_npy(path, 3);
    EXPECT_EQ(g.edges(), (std::vector<Edge>{{1, 0}, {2, 1}, {4, 0}}));
}

// ---------------------------------------------------------------- malformed files

namespace {

struct Malformed {
    const char* name;
    std::string bytes;
    const char* hint;  // a word the message must contain
};

std::string particles_file(const std::string& dict_and_pad, const std::string& data) {
    // A 1.0 header around a hand-made dict, padded to 64 as numpy would.
    std::string text = dict_and_pad;
    while ((10 + text.size() + 1) % 64 != 0) text += ' ';
    text += '\n';
    std::string h = std::string("\x93NUMPY\x01\x00", 8);
    h += static_cast<char>(text.size() & 0xFF);
    h += static_cast<char>(text.size() >> 8);
    return h + text + data;
}

std::string row(double id, double x, double y, double r) { return le64(id) + le64(x) + le64(y) + le64(r); }

std::vector<Malformed> malformed_particles() {
    const std::string ok_row = row(1, 1, 1, 1);
    const std::string good = io::npy_header("<f8", 1, 4) + ok_row;
    std::vector<Malformed> v;
    v.push_back({"empty", "", "empty"});
    v.push_back({"short_magic", "\x93NUM", "magic"});
    v.push_back({"text_file", "id,x,y,r\n1,1,1,1\n", "magic"});
    std::string version = good;
    version[6] = '\x03';
    v.push_back({"version_3", version, "version 3.0"});
    v.push_back({"header_truncated", good.substr(0, 40), "truncated"});
    std::string no_newline = good;
    no_newline[127] = ' ';
    v.push_back({"header_no_newline", no_newline, "\\n"});
    std::string long_len = good;
    long_len[9] = '\x7F';  // the header would run past the end of the file
    v.push_back({"header_length_past_end", long_len, "truncated"});
    v.push_back({"dtype_f4", particles_file("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 4), }",
                                            std::string(16, '\0')),
                 "dtype '<f4'"});
    v.push_back({"big_endian", particles_file("{'descr': '>f8', 'fortran_order': False, 'shape': (1, 4), }", ok_row),
                 "dtype '>f8'"});
    v.push_back({"fortran", particles_file("{'descr': '<f8', 'fortran_order': True, 'shape': (1, 4), }", ok_row),
                 "fortran_order"});
    v.push_back({"order_not_bool", particles_file("{'descr': '<f8', 'fortran_order': 0, 'shape': (1, 4), }", ok_row),
                 "True or False"});
    // (n, 5) is a sphere file (id, x, y, z, r): five columns are fine, six are not.
    v.push_back({"six_columns",
                 particles_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 6), }", ok_row + le64(1.0) + le64(1.0)),
                 "shape (1, 6)"});
    v.push_back({"one_dimensional", particles_file("{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }", ok_row),
                 "shape (4,)"});
    v.push_back({"three_dimensional",
                 particles_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 4, 1), }", ok_row),
                 "shape (1, 4, 1)"});
    v.push_back({"negative_shape", particles_file("{'descr': '<f8', 'fortran_order': False, 'shape': (-1, 4), }", ok_row),
                 "non-negative"});
    v.push_back({"missing_shape", particles_file("{'descr': '<f8', 'fortran_order': False, }", ok_row),
                 "'shape' is missing"});
    v.push_back({"extra_key",
                 particles_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 4), 'x': 1, }", ok_row),
                 "unexpected key 'x'"});
    v.push_back({"duplicate_key",
                 particles_file("{'descr': '<f8', 'descr': '<f8', 'fortran_order': False, 'shape': (1, 4), }", ok_row),
                 "twice"});
    v.push_back({"not_a_dict", particles_file("['<f8', False, (1, 4)]", ok_row), "expected '{'"});
    v.push_back({"garbage_after_dict",
                 particles_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 4), } x", ok_row), "after"});
    v.push_back({"unterminated_string", particles_file("{'descr': '<f8, 'fortran_order': False, 'shape': (1, 4), }", ok_row),
                 "header"});
    v.push_back({"data_truncated", good.substr(0, good.size() - 1), "truncated"});
    v.push_back({"data_missing_row", io::npy_header("<f8", 2, 4) + ok_row, "truncated"});
    v.push_back({"trailing_bytes", good + "x", "trailing"});
    v.push_back({"id_zero", io::npy_header("<f8", 1, 4) + row(0, 1, 1, 1), "row 1: id 0 out of order"});
    v.push_back({"id_out_of_order", io::npy_header("<f8", 2, 4) + ok_row + row(3, 1, 1, 1), "row 2: id 3"});
    v.push_back({"id_fraction", io::npy_header("<f8", 1, 4) + row(1.5, 1, 1, 1), "id 1.5"});
    v.push_back({"x_nan", io::npy_header("<f8", 1, 4) + row(1, std::nan(""), 1, 1), "x nan is not finite"});
    v.push_back({"y_inf", io::npy_header("<f8", 1, 4) + row(1, 1, HUGE_VAL, 1), "y inf is not finite"});
    v.push_back({"r_negative", io::npy_header("<f8", 1, 4) + row(1, 1, 1, -2), "radius -2 is not positive"});
    v.push_back({"r_zero", io::npy_header("<f8", 1, 4) + row(1, 1, 1, 0), "radius 0"});
    return v;
}

}  // namespace

TEST(NpyParticles, RejectsMalformedFiles) {
    TempDir dir;
    for (const Malformed& m : malformed_particles()) {
        SCOPED_TRACE(m.name);
        const std::string path = dir.file(std::string(m.name) + ".npy");
        spit(path, m.bytes);
        Packing p;
        p.push_back(5, 5, 5);
        expect_input_error([&] { io::read_particles_npy(path, p); }, {path, m.hint});
        EXPECT_EQ(p.size(), 1u);  // untouched on failure
    }
    // A valid file of the same shape reads: the cases above fail for their
    // own reason, not for one they share.
    const std::string path = dir.file("good.npy");
    spit(path, io::npy_header("<f8", 1, 4) + row(1, 1, 1, 1));
    Packing p;
    EXPECT_NO_THROW(io::read_particles_npy(path, p));
    EXPECT_EQ(p.size(), 1u);
}

TEST(NpyParticles, ReadsNumpyFormatVariations) {
    TempDir dir;
    const std::string path = dir.file("p.npy");
    // Keys in another order, double quotes, no trailing comma, a version 2.0
    // header: all valid .npy files of the right array.
    spit(path, particles_file("{\"shape\": (1,4), \"fortran_order\": False, \"descr\": \"<f8\"}", row(1, 2, 3, 4)));
    Packing p;
    io::read_particles_npy(path, p);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p.x[0], 2.0);
    EXPECT_EQ(p.y[0], 3.0);
    EXPECT_EQ(p.r[0], 4.0);

    std::string text = "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 4), }";
    while ((12 + text.size() + 1) % 64 != 0) text += ' ';
    text += '\n';
    std::string v2 = std::string("\x93NUMPY\x02\x00", 8) + le32(static_cast<std::uint32_t>(text.size())) + text +
                     row(1, 5, 6, 7);
    spit(path, v2);
    io::read_particles_npy(path, p);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p.r[0], 7.0);
}

TEST(NpyParticles, UnreadablePathsNameTheFile) {
    TempDir dir;
    Packing p;
    expect_input_error([&] { io::read_particles_npy(dir.file("nope.npy"), p); }, {"cannot read", "nope.npy"});
    fs::create_directory(dir.file("folder.npy"));
    expect_input_error([&] { io::read_particles_npy(dir.file("folder.npy"), p); }, {"cannot read", "folder.npy"});
    expect_input_error([&] { (void)io::read_contacts_npy(dir.file("nope.npy"), 3); }, {"cannot read", "nope.npy"});
}

TEST(NpyContacts, RejectsMalformedFiles) {
    TempDir dir;
    const auto pair = [](std::uint32_t a, std::uint32_t b) { return le32(a) + le32(b); };
    const std::vector<Malformed> cases = {
        {"float_dtype", io::npy_header("<f8", 1, 2) + le64(2.0) + le64(1.0), "dtype '<f8'"},
        {"int64_dtype", io::npy_header("<i8", 1, 2) + le64(std::uint64_t{2}) + le64(std::uint64_t{1}), "dtype '<i8'"},
        {"three_columns", io::npy_header("<i4", 1, 3) + pair(2, 1) + le32(0), "shape (1, 3)"},
        {"row_not_above_col", io::npy_header("<i4", 1, 2) + pair(1, 2), "row 1: pair (1, 2) does not have row > col"},
        {"diagonal", io::npy_header("<i4", 1, 2) + pair(2, 2), "row > col"},
        {"zero_index", io::npy_header("<i4", 2, 2) + pair(2, 1) + pair(1, 0), "row 2: index (1, 0) out of range 1..7"},
        {"past_the_lid", io::npy_header("<i4", 1, 2) + pair(8, 1), "out of range 1..7"},
        {"negative", io::npy_header("<i4", 1, 2) + pair(2, 0xFFFFFFFFu), "index (2, -1)"},
        {"wall_wall", io::npy_header("<i4", 1, 2) + pair(5, 4), "joins two walls"},
        {"truncated", io::npy_header("<i4", 2, 2) + pair(2, 1) + le32(3), "truncated"},
        {"trailing", io::npy_header("<i4", 1, 2) + pair(2, 1) + "\n", "trailing"},
    };
    for (const Malformed& m : cases) {
        SCOPED_TRACE(m.name);
        const std::string path = dir.file(std::string(m.name) + ".npy");
        spit(path, m.bytes);
        expect_input_error([&] { (void)io::read_contacts_npy(path, 3); }, {path, m.hint});
    }
    // With 3 discs, 7 nodes: (7, 3) is the lid over disc 3, valid as '<u4' too.
    const std::string path = dir.file("good.npy");
    spit(path, io::npy_header("<u4", 1, 2) + pair(7, 3));
    EXPECT_EQ(io::read_contacts_npy(path, 3).edges(), (std::vector<Edge>{{6, 2}}));
}

// ---------------------------------------------------------------- atomic writes

// The parent of the target is a regular file: nothing can be created there,
// not even by root.
TEST(NpyWrite, UnwritablePathThrowsAndLeavesNothing) {
    TempDir dir;
    const std::string blocker = dir.file("plain_file");
    spit(blocker, "x");
    const std::string target = blocker + "/particles.npy";
    expect_input_error([&] { io::write_particles_npy(target, tiny_packing()); }, {"cannot write '" + target + "'"});
    expect_input_error([&] { io::write_contacts_npy(target, tiny_graph()); }, {"cannot write '" + target + "'"});
    const std::string missing = dir.file("no/such/folder/contacts.npy");
    expect_input_error([&] { io::write_contacts_npy(missing, tiny_graph()); }, {"cannot write '" + missing + "'"});
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"plain_file"});
    EXPECT_EQ(slurp(blocker), "x");
}

// The rename fails (the target is a folder): the error names the target and
// the temporary file is gone.
TEST(NpyWrite, FailedRenameRemovesTemporaryFile) {
    TempDir dir;
    const std::string target = dir.file("particles.npy");
    fs::create_directory(target);
    expect_input_error([&] { io::write_particles_npy(target, random_packing(50000, 1)); },
                       {"cannot write '" + target + "'"});
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"particles.npy"});
    EXPECT_TRUE(fs::is_directory(target));
}

TEST(NpyWrite, ReplacesAnOldFile) {
    TempDir dir;
    const std::string path = dir.file("contacts.npy");
    spit(path, "old");
    io::write_contacts_npy(path, tiny_graph());
    EXPECT_EQ(io::read_contacts_npy(path, 3).edges(), tiny_graph().edges());
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"contacts.npy"});
}

TEST(NpyWrite, MismatchedPackingIsALogicError) {
    TempDir dir;
    Packing p = tiny_packing();
    p.x.pop_back();
    EXPECT_THROW(io::write_particles_npy(dir.file("p.npy"), p), std::invalid_argument);
    EXPECT_TRUE(dir.listing().empty());
}

// ---------------------------------------------------------------- numpy itself

namespace {

/// A python3 that can import numpy: $POURPACK_PYTHON, then python3 on the
/// PATH, then Debian's /usr/bin/python3 (python3-numpy); "" when none can.
std::string python_with_numpy() {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("POURPACK_PYTHON"); env != nullptr && *env != '\0') candidates.emplace_back(env);
    candidates.emplace_back("python3");
    candidates.emplace_back("/usr/bin/python3");
    for (const auto& c : candidates)
        if (std::system(("'" + c + "' -c 'import numpy' >/dev/null 2>&1").c_str()) == 0) return c;
    return "";
}

/// Runs `script` with python; returns its stdout; fails the test on a
/// non-zero exit.
std::string run_python(const std::string& python, const TempDir& dir, const std::string& script) {
    const std::string py = dir.file("script.py"), out = dir.file("script.out");
    spit(py, script);
    const int status = std::system(("'" + python + "' '" + py + "' >'" + out + "' 2>&1").c_str());
    const std::string text = slurp(out);
    EXPECT_EQ(status, 0) << text;
    return text;
}

}  // namespace

TEST(NpyNumpy, LoadsOurFilesAndResavesThemIdentically) {
    const std::string python = python_with_numpy();
    if (python.empty()) GTEST_SKIP() << "no python3 with numpy (apt-get install python3-numpy)";
    TempDir dir;
    const Packing p = random_packing(40000, 7);
    const ContactGraph g = random_graph(40000, 3, 9);
    io::write_particles_npy(dir.file("p.npy"), p);
    io::write_contacts_npy(dir.file("c.npy"), g);
    const std::string out = run_python(python, dir,
                                       "import numpy as np, sys\n"
                                       "d = sys.argv[0].rsplit('/', 1)[0]\n"
                                       "p = np.load(d + '/p.npy'); c = np.load(d + '/c.npy')\n"
                                       "assert p.dtype == np.dtype('<f8') and p.shape == (40000, 4), (p.dtype, p.shape)\n"
                                       "assert c.dtype == np.dtype('<i4') and c.shape[1] == 2, (c.dtype, c.shape)\n"
                                       "assert p.flags.c_contiguous and c.flags.c_contiguous\n"
                                       "assert (p[:, 0] == np.arange(1, 40001)).all()\n"
                                       "assert (c[:, 0] > c[:, 1]).all() and c.min() >= 1 and c.max() <= 40004\n"
                                       "np.save(d + '/p2.npy', p); np.save(d + '/c2.npy', c)\n"
                                       "with open(d + '/dump.txt', 'w') as f:\n"
                                       "    for v in p[::997].ravel(): f.write(v.view('<u8').item().__str__() + '\\n')\n"
                                       "    for v in c[::997].ravel(): f.write(str(int(v)) + '\\n')\n"
                                       "print(len(c))\n");
    EXPECT_EQ(out, std::to_string(g.edges().size()) + "\n");
    // numpy writes exactly the bytes we wrote: header, padding and data.
    EXPECT_EQ(slurp(dir.file("p2.npy")), slurp(dir.file("p.npy")));
    EXPECT_EQ(slurp(dir.file("c2.npy")), slurp(dir.file("c.npy")));
    // And the values numpy sees are ours (raw bits of every 997th row).
    std::istringstream dump(slurp(dir.file("dump.txt")));
    for (std::size_t i = 0; i < p.size(); i += 997) {
        std::uint64_t bits[4];
        for (auto& b : bits) dump >> b;
        EXPECT_EQ(bits[0], std::bit_cast<std::uint64_t>(static_cast<double>(i + 1)));
        EXPECT_EQ(bits[1], std::bit_cast<std::uint64_t>(p.x[i]));
        EXPECT_EQ(bits[2], std::bit_cast<std::uint64_t>(p.y[i]));
        EXPECT_EQ(bits[3], std::bit_cast<std::uint64_t>(p.r[i]));
    }
    for (std::size_t i = 0; i < g.edges().size(); i += 997) {
        std::uint64_t row = 0, col = 0;
        dump >> row >> col;
        EXPECT_EQ(row, g.edges()[i].row + 1u);
        EXPECT_EQ(col, g.edges()[i].col + 1u);
    }
    EXPECT_TRUE(dump.good());
}

// The header formula against numpy's own for many descr lengths and shapes.
// 79 consecutive descr lengths cover every header length modulo 64, so this
// includes the case where the text alone is already aligned (numpy then pads
// a full 64 bytes).
TEST(NpyNumpy, HeaderFormulaMatchesNumpy) {
    const std::string python = python_with_numpy();
    if (python.empty()) GTEST_SKIP() << "no python3 with numpy (apt-get install python3-numpy)";
    TempDir dir;
    const std::string out = run_python(python, dir,
                                       "import io, numpy.lib.format as f\n"
                                       "for k in range(1, 80):\n"
                                       "    for rows in (0, 7, 12345678901, 18446744073709551615):\n"
                                       "        for cols in (2, 4):\n"
                                       "            b = io.BytesIO()\n"
                                       "            d = {'descr': '<' + 'a' * k, 'fortran_order': False, 'shape': (rows, cols)}\n"
                                       "            f._write_array_header(b, d, (1, 0))\n"
                                       "            print(k, rows, cols, b.getvalue().hex())\n");
    std::istringstream lines(out);
    std::size_t count = 0;
    std::size_t k = 0;
    std::uint64_t rows = 0, cols = 0;
    std::string hex;
    while (lines >> k >> rows >> cols >> hex) {
        std::string descr(k + 1, 'a');  // "<aaa...": built so, not as "<" + string (a GCC 12 -Wrestrict false alarm)
        descr[0] = '<';
        const std::string ours = io::npy_header(descr, rows, cols);
        std::string ours_hex;
        for (const unsigned char c : ours) {
            static const char digits[] = "0123456789abcdef";
            ours_hex += digits[c >> 4];
            ours_hex += digits[c & 15];
        }
        EXPECT_EQ(ours_hex, hex) << "descr length " << k + 1 << ", shape (" << rows << ", " << cols << ")";
        ++count;
    }
    EXPECT_EQ(count, 79u * 4 * 2);
}

TEST(NpyNumpy, ReadsFilesNumpyWrote) {
    const std::string python = python_with_numpy();
    if (python.empty()) GTEST_SKIP() << "no python3 with numpy (apt-get install python3-numpy)";
    TempDir dir;
    run_python(python, dir,
               "import numpy as np, sys\n"
               "d = sys.argv[0].rsplit('/', 1)[0]\n"
               "n = 1000\n"
               "p = np.empty((n, 4)); p[:, 0] = np.arange(1, n + 1)\n"
               "p[:, 1] = np.linspace(0, 1, n); p[:, 2] = np.linspace(5, 6, n) ** 2; p[:, 3] = 0.1 + np.arange(n) / 7\n"
               "np.save(d + '/p.npy', p)\n"
               "np.save(d + '/pf.npy', np.asfortranarray(p))\n"
               "np.save(d + '/p32.npy', p.astype(np.float32))\n"
               "c = np.array([[2, 1], [1001, 1], [1002, 2], [1000, 999]], dtype=np.int32)\n"
               "np.save(d + '/c.npy', c); np.save(d + '/cu.npy', c.astype('<u4')); np.save(d + '/c64.npy', c.astype(np.int64))\n");
    Packing p;
    io::read_particles_npy(dir.file("p.npy"), p);
    ASSERT_EQ(p.size(), 1000u);
    for (std::size_t i = 0; i < 1000; ++i) {
        const double t = static_cast<double>(i) / 999.0;
        EXPECT_NEAR(p.x[i], t, 1e-15);
        EXPECT_EQ(p.r[i], 0.1 + static_cast<double>(i) / 7.0);
    }
    expect_input_error([&] { io::read_particles_npy(dir.file("pf.npy"), p); }, {"fortran_order"});
    expect_input_error([&] { io::read_particles_npy(dir.file("p32.npy"), p); }, {"dtype '<f4'"});
    // Floor (1001) under disc 1, left wall (1002) at disc 2; sorted on reading.
    const std::vector<Edge> want = {{1, 0}, {999, 998}, {1000, 0}, {1001, 1}};
    EXPECT_EQ(io::read_contacts_npy(dir.file("c.npy"), 1000).edges(), want);
    EXPECT_EQ(io::read_contacts_npy(dir.file("cu.npy"), 1000).edges(), want);
    expect_input_error([&] { (void)io::read_contacts_npy(dir.file("c64.npy"), 1000); }, {"dtype '<i8'"});
}
