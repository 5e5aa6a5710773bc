// The exchange formats (include/pourpack/export.hpp, docs/formats.md): the
// exact content of each on hand-made packings (checked by hand), exact number
// round trips, and bad input (nothing written). tests/formats/ reads the
// same files with the real programs.

#include <gtest/gtest.h>
#include <matio.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "io/export_common.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/error.hpp"
#include "pourpack/export.hpp"
#include "pourpack/version.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace pourpack;
using pourpack::testing::expect_input_error;
using pourpack::testing::run_cli;
using pourpack::testing::slurp;

namespace {

struct TempDir : pourpack::testing::TempDir {
    TempDir() : pourpack::testing::TempDir("export") {}
};

// Three unit discs in a 10 x 8 box: 1 and 2 side by side on the floor (1
// against the left wall), 3 resting on both at height 1 + sqrt(3).
Packing three_discs(double height = 8.0) {
    Packing p;
    p.box = Container{10.0, height};
    p.push_back(1.0, 1.0, 1.0);
    p.push_back(3.0, 1.0, 1.0);
    p.push_back(2.0, 1.0 + std::sqrt(3.0), 1.0);
    return p;
}

// Two spheres of radius 1 side by side on the floor of a periodic 10^3 box.
Packing two_spheres() {
    Packing p;
    p.box = Container{10.0, 10.0, 10.0, 3, true};
    p.push_back(2.0, 2.0, 1.0, 1.0);
    p.push_back(4.0, 2.0, 1.0, 1.0);
    return p;
}

io::ExportMetadata metadata() {
    io::ExportMetadata m;
    m.eps = 1e-9;
    m.seed = 18446744073709551615ull;  // not representable as a double
    m.distribution = "R = 1";
    m.rmin = 1.0;
    m.rmax = 1.0;
    return m;
}

// Hand-checked: repr(1 + math.sqrt(3)) in Python, the shortest round trip.
const std::string kSqrt3Plus1 = "2.732050807568877";

TEST(ExportShortest, NumbersAreTheShortestTextThatReadsBackExactly) {
    EXPECT_EQ(io::detail::shortest(0.1), "0.1");
    EXPECT_EQ(io::detail::shortest(1.0 + std::sqrt(3.0)), kSqrt3Plus1);
    EXPECT_EQ(io::detail::shortest(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(io::detail::shortest(5e-324), "5e-324");
    for (const double v : {0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 123456789.123456789, 5e-324, 1.7976931348623157e308}) {
        double back = 0;
        ASSERT_TRUE(io::detail::parse_double(io::detail::shortest(v), back));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v)) << v;
    }
}

TEST(ExportFormats, NamesAndFiles) {
    EXPECT_EQ(io::parse_export_format("mat"), io::ExportFormat::Mat);
    EXPECT_EQ(io::parse_export_format("xyz"), io::ExportFormat::Xyz);
    EXPECT_EQ(io::parse_export_format("lammps"), io::ExportFormat::Lammps);
    EXPECT_EQ(io::parse_export_format("vtp"), io::ExportFormat::Vtp);
    EXPECT_STREQ(io::export_file_name(io::ExportFormat::Lammps), "packing.data");
    EXPECT_STREQ(io::export_format_name(io::ExportFormat::Vtp), "vtp");
    expect_input_error([] { io::parse_export_format("MAT"); }, {"'MAT'", "mat, xyz, lammps or vtp"});
    expect_input_error([] { io::parse_export_format(""); }, {"''"});
}

TEST(ExportXyz, HandCheckedDiscs) {
    TempDir dir;
    const Packing p = three_discs();
    io::write_xyz(dir.file("p.xyz"), p, ContactGraph::build(p, 1e-9), p.box, metadata());
    EXPECT_EQ(slurp(dir.file("p.xyz")),
              "3\n"
              "Lattice=\"10 0 0 0 8 0 0 0 2\" Origin=\"0 0 -1\" Properties=id:I:1:pos:R:3:radius:R:1 pbc=\"F F F\" "
              "dimension=2\n"
              "1 1 1 0 1\n"
              "2 3 1 0 1\n"
              "3 2 " + kSqrt3Plus1 + " 0 1\n");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"p.xyz"});  // no temporary left
}

TEST(ExportXyz, PeriodicSpheresAndAnOpenTop) {
    TempDir dir;
    const Packing s = two_spheres();
    io::write_xyz(dir.file("s.xyz"), s, ContactGraph::build(s, 1e-9), s.box, metadata());
    EXPECT_EQ(slurp(dir.file("s.xyz")),
              "2\n"
              "Lattice=\"10 0 0 0 10 0 0 0 10\" Origin=\"0 0 0\" Properties=id:I:1:pos:R:3:radius:R:1 pbc=\"T T F\" "
              "dimension=3\n"
              "1 2 2 1 1\n"
              "2 4 2 1 1\n");
    // Periodic discs wrap along x only; an open top is closed at the top.
    Packing d = three_discs(std::numeric_limits<double>::infinity());
    d.box.periodic = true;
    io::write_xyz(dir.file("d.xyz"), d, ContactGraph::build(d, 1e-9), d.box, metadata());
    const std::string text = slurp(dir.file("d.xyz"));
    EXPECT_NE(text.find("Lattice=\"10 0 0 0 3.732050807568877 0 0 0 2\""), std::string::npos) << text;
    EXPECT_NE(text.find("pbc=\"T F F\""), std::string::npos) << text;
}

TEST(ExportLammps, HandCheckedDiscs) {
    TempDir dir;
    const Packing p = three_discs();
    io::write_lammps_data(dir.file("p.data"), p, ContactGraph::build(p, 1e-9), p.box, metadata());
    EXPECT_EQ(slurp(dir.file("p.data")),
              std::string("LAMMPS data file (atom_style sphere) written by pourpack ") + version +
                  ": discs, 2D (use dimension 2), walls on every side, eps 1e-09\n"
                  "\n"
                  "3 atoms\n"
                  "1 atom types\n"
                  "\n"
                  "0 10 xlo xhi\n"
                  "0 8 ylo yhi\n"
                  "-1 1 zlo zhi\n"
                  "\n"
                  "Atoms # sphere\n"
                  "\n"
                  "1 1 2 1 1 1 0\n"
                  "2 1 2 1 3 1 0\n"
                  "3 1 2 1 2 " + kSqrt3Plus1 + " 0\n");
}

TEST(ExportLammps, SpheresBoxAndColumns) {
    TempDir dir;
    Packing s = two_spheres();
    s.r[1] = 0.1;  // diameter 0.2: exactly twice the radius, shortest text
    s.x[1] = 3.1;
    io::write_lammps_data(dir.file("s.data"), s, ContactGraph::build(s, 1e-9), s.box, metadata());
    const std::string text = slurp(dir.file("s.data"));
    for (const char* line : {"spheres, 3D, periodic in x and y", "\n2 atoms\n", "\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n",
                             "\n1 1 2 1 2 2 1\n2 1 0.2 1 3.1 2 1\n"})
        EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
}

// ----------------------------------------------------------------- .vtp

std::vector<unsigned char> base64_decode(const std::string& s) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::vector<unsigned char> out;
    EXPECT_EQ(s.size() % 4, 0u);
    for (std::size_t i = 0; i + 3 < s.size(); i += 4) {
        const int a = value(s[i]), b = value(s[i + 1]), c = s[i + 2] == '=' ? 0 : value(s[i + 2]),
                  d = s[i + 3] == '=' ? 0 : value(s[i + 3]);
        EXPECT_TRUE(a >= 0 && b >= 0 && c >= 0 && d >= 0) << s.substr(i, 4);
        const unsigned v = (unsigned(a) << 18) | (unsigned(b) << 12) | (unsigned(c) << 6) | unsigned(d);
        out.push_back(static_cast<unsigned char>(v >> 16));
        if (s[i + 2] != '=') out.push_back(static_cast<unsigned char>(v >> 8));
        if (s[i + 3] != '=') out.push_back(static_cast<unsigned char>(v));
    }
    return out;
}

/// The arrays of a .vtp written by write_vtp, decoded: (section, name) ->
/// bytes, in file order.
struct VtpArray {
    std::string type, name;
    std::vector<unsigned char> bytes;
};
std::vector<VtpArray> read_vtp(const std::string& text) {
    const std::size_t start = text.find("<AppendedData encoding=\"base64\">\n   _");
    const std::size_t end = text.find("\n  </AppendedData>");
    EXPECT_NE(start, std::string::npos);
    EXPECT_NE(end, std::string::npos);
    const std::string data = text.substr(start + 37, end - start - 37);
    std::vector<VtpArray> arrays;
    // Each <DataArray type="T" Name="N" [NumberOfComponents="3"] format="appended" offset="O"/>.
    auto attribute = [&](std::size_t from, const std::string& key) {
        const std::size_t at = text.find(" " + key + "=\"", from);
        EXPECT_LT(at, start) << key;
        const std::size_t value = at + key.size() + 3;
        return text.substr(value, text.find('"', value) - value);
    };
    for (std::size_t at = text.find("<DataArray "); at < start; at = text.find("<DataArray ", at + 1)) {
        EXPECT_EQ(attribute(at, "format"), "appended");
        const std::size_t offset = std::stoull(attribute(at, "offset"));
        const auto header = base64_decode(data.substr(offset, 12));
        EXPECT_EQ(header.size(), 8u);
        std::uint64_t bytes = 0;
        std::memcpy(&bytes, header.data(), 8);
        arrays.push_back({attribute(at, "type"), attribute(at, "Name"), base64_decode(data.substr(offset + 12, 4 * ((bytes + 2) / 3)))});
        EXPECT_EQ(arrays.back().bytes.size(), bytes) << arrays.back().name;
    }
    return arrays;
}

template <class T>
std::vector<T> as(const VtpArray& a) {
    std::vector<T> v(a.bytes.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), a.bytes.data(), v.size() * sizeof(T));
    return v;
}

TEST(ExportVtp, HandCheckedDiscs) {
    TempDir dir;
    const Packing p = three_discs();
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    // Contacts: 1-2, 1-3, 2-3; 1 and 2 on the floor, 1 against the left wall.
    ASSERT_EQ(g.edges().size(), 6u);
    io::write_vtp(dir.file("p.vtp"), p, g, p.box, metadata());
    const std::string text = slurp(dir.file("p.vtp"));
    EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n", 0), 0u);
    EXPECT_NE(text.find("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">"),
              std::string::npos);
    EXPECT_NE(text.find("<Piece NumberOfPoints=\"3\" NumberOfVerts=\"3\" NumberOfLines=\"3\""), std::string::npos);
    EXPECT_NE(text.find("1 floor, 2 left, 4 right, 8 lid"), std::string::npos);
    const auto a = read_vtp(text);
    ASSERT_EQ(a.size(), 9u);
    EXPECT_EQ(a[0].name, "id");
    EXPECT_EQ(as<std::int64_t>(a[0]), (std::vector<std::int64_t>{1, 2, 3}));
    EXPECT_EQ(a[1].name, "radius");
    EXPECT_EQ(as<double>(a[1]), (std::vector<double>{1, 1, 1}));
    EXPECT_EQ(a[2].name, "coordination");
    EXPECT_EQ(as<std::int32_t>(a[2]), (std::vector<std::int32_t>{2, 2, 2}));
    EXPECT_EQ(a[3].name, "walls");
    EXPECT_EQ(as<std::uint8_t>(a[3]), (std::vector<std::uint8_t>{3, 1, 0}));  // floor + left, floor, none
    EXPECT_EQ(a[4].name, "Points");
    EXPECT_EQ(as<double>(a[4]), (std::vector<double>{1, 1, 0, 3, 1, 0, 2, 1 + std::sqrt(3.0), 0}));
    EXPECT_EQ(as<std::int64_t>(a[5]), (std::vector<std::int64_t>{0, 1, 2}));  // vertices
    EXPECT_EQ(as<std::int64_t>(a[6]), (std::vector<std::int64_t>{1, 2, 3}));
    EXPECT_EQ(as<std::int64_t>(a[7]), (std::vector<std::int64_t>{0, 1, 0, 2, 1, 2}));  // lines
    EXPECT_EQ(as<std::int64_t>(a[8]), (std::vector<std::int64_t>{2, 4, 6}));
}

TEST(ExportVtp, ArraysOfEveryLengthEncodeExactly) {
    // n = 1..7 particles: every padding case of base64 in every array.
    TempDir dir;
    for (std::size_t n = 1; n <= 7; ++n) {
        Packing p;
        p.box = Container{100.0, 10.0};
        for (std::size_t i = 0; i < n; ++i) p.push_back(1.0 + 2.0 * static_cast<double>(i), 1.0, 1.0 / 3.0 + 0.5);
        const ContactGraph g = ContactGraph::build(p, 1e-9);
        io::write_vtp(dir.file("p.vtp"), p, g, p.box, metadata());
        const auto a = read_vtp(slurp(dir.file("p.vtp")));
        ASSERT_EQ(a.size(), 9u);
        EXPECT_EQ(as<double>(a[1]), p.r) << n;
        EXPECT_EQ(as<std::uint8_t>(a[3]).size(), n);
        EXPECT_EQ(as<std::int64_t>(a[7]).size(), 0u);  // no particle touches another (gaps of 2/3)
    }
}

TEST(ExportVtp, SpheresHaveTheirHeightAndSixWalls) {
    TempDir dir;
    const Packing s = two_spheres();
    io::write_vtp(dir.file("s.vtp"), s, ContactGraph::build(s, 1e-9), s.box, metadata());
    const std::string text = slurp(dir.file("s.vtp"));
    EXPECT_NE(text.find("1 floor, 2 left, 4 right, 8 front, 16 back, 32 lid"), std::string::npos);
    const auto a = read_vtp(text);
    EXPECT_EQ(as<double>(a[4]), (std::vector<double>{2, 2, 1, 4, 2, 1}));
    EXPECT_EQ(as<std::uint8_t>(a[3]), (std::vector<std::uint8_t>{1, 1}));  // the floor; periodic sides touch nothing
    EXPECT_EQ(as<std::int64_t>(a[7]), (std::vector<std::int64_t>{0, 1}));
}

// ----------------------------------------------------------------- .mat

struct MatFile {
    explicit MatFile(const std::string& path) : mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY)) {}
    ~MatFile() {
        for (matvar_t* v : vars) Mat_VarFree(v);
        if (mat != nullptr) Mat_Close(mat);
    }
    matvar_t* read(const char* name) {
        matvar_t* v = Mat_VarRead(mat, name);
        if (v != nullptr) vars.push_back(v);
        return v;
    }
    mat_t* mat;
    std::vector<matvar_t*> vars;
};

double scalar_field(matvar_t* params, const char* name) {
    matvar_t* f = Mat_VarGetStructFieldByName(params, name, 0);
    EXPECT_NE(f, nullptr) << name;
    if (f == nullptr) return std::nan("");
    EXPECT_EQ(f->class_type, MAT_C_DOUBLE) << name;
    return *static_cast<const double*>(f->data);
}

TEST(ExportMat, HandCheckedDiscs) {
    TempDir dir;
    const Packing p = three_discs();
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    io::write_mat(dir.file("p.mat"), p, g, p.box, metadata());
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"p.mat"});
    MatFile m(dir.file("p.mat"));
    ASSERT_NE(m.mat, nullptr);
    EXPECT_EQ(Mat_GetVersion(m.mat), MAT_FT_MAT5);

    matvar_t* P = m.read("P");
    ASSERT_NE(P, nullptr);
    ASSERT_EQ(P->rank, 2);
    EXPECT_EQ(P->dims[0], 3u);
    EXPECT_EQ(P->dims[1], 4u);
    const auto* pd = static_cast<const double*>(P->data);
    EXPECT_EQ(std::vector<double>(pd, pd + 12),
              (std::vector<double>{1, 2, 3, 1, 3, 2, 1, 1, 1 + std::sqrt(3.0), 1, 1, 1}));  // column-major

    matvar_t* C = m.read("C");
    ASSERT_NE(C, nullptr);
    EXPECT_EQ(C->class_type, MAT_C_SPARSE);
    EXPECT_EQ(C->dims[0], 7u);
    EXPECT_EQ(C->dims[1], 7u);
    const auto* sp = static_cast<const mat_sparse_t*>(C->data);
    // Columns (0-based): disc 0 touches 1, 2, floor 3, left 4; disc 1: 0, 2,
    // 3; disc 2: 0, 1; floor: 0, 1; left: 0; right and lid nothing.
    EXPECT_EQ(std::vector<mat_uint32_t>(sp->jc, sp->jc + sp->njc), (std::vector<mat_uint32_t>{0, 4, 7, 9, 11, 12, 12, 12}));
    EXPECT_EQ(std::vector<mat_uint32_t>(sp->ir, sp->ir + sp->nir),
              (std::vector<mat_uint32_t>{1, 2, 3, 4, 0, 2, 3, 0, 1, 0, 1, 0}));
    const auto* ones = static_cast<const double*>(sp->data);
    EXPECT_EQ(std::vector<double>(ones, ones + sp->ndata), std::vector<double>(12, 1.0));

    matvar_t* walls = m.read("walls");
    ASSERT_NE(walls, nullptr);
    EXPECT_EQ(walls->class_type, MAT_C_CELL);
    const char* names[] = {"floor", "left", "right", "lid"};
    for (int k = 0; k < 4; ++k) {
        matvar_t* cell = Mat_VarGetCell(walls, k);
        ASSERT_NE(cell, nullptr);
        EXPECT_EQ(cell->class_type, MAT_C_CHAR);
        EXPECT_EQ(std::string(static_cast<const char*>(cell->data), cell->dims[1]), names[k]);
    }
    matvar_t* nodes = m.read("wall_nodes");
    ASSERT_NE(nodes, nullptr);
    const auto* nd = static_cast<const double*>(nodes->data);
    EXPECT_EQ(std::vector<double>(nd, nd + 4), (std::vector<double>{4, 5, 6, 7}));

    matvar_t* params = m.read("params");
    ASSERT_NE(params, nullptr);
    EXPECT_EQ(params->class_type, MAT_C_STRUCT);
    EXPECT_EQ(scalar_field(params, "n"), 3.0);
    EXPECT_EQ(scalar_field(params, "dimension"), 2.0);
    EXPECT_EQ(scalar_field(params, "width"), 10.0);
    EXPECT_EQ(scalar_field(params, "height"), 8.0);
    EXPECT_EQ(scalar_field(params, "eps"), 1e-9);
    EXPECT_EQ(scalar_field(params, "neck"), 0.0);
    EXPECT_EQ(scalar_field(params, "rmin"), 1.0);
    EXPECT_EQ(Mat_VarGetStructFieldByName(params, "depth", 0), nullptr);  // 2D
    matvar_t* seed = Mat_VarGetStructFieldByName(params, "seed", 0);
    ASSERT_NE(seed, nullptr);
    EXPECT_EQ(seed->class_type, MAT_C_UINT64);
    EXPECT_EQ(*static_cast<const mat_uint64_t*>(seed->data), 18446744073709551615ull);  // exact
    matvar_t* periodic = Mat_VarGetStructFieldByName(params, "periodic", 0);
    ASSERT_NE(periodic, nullptr);
    EXPECT_TRUE(periodic->isLogical);
    EXPECT_EQ(*static_cast<const mat_uint8_t*>(periodic->data), 0);
    matvar_t* dist = Mat_VarGetStructFieldByName(params, "distribution", 0);
    ASSERT_NE(dist, nullptr);
    EXPECT_EQ(std::string(static_cast<const char*>(dist->data), dist->dims[1]), "R = 1");
}

TEST(ExportMat, SpheresAndAnOpenTopAndNoMetadata) {
    TempDir dir;
    const Packing s = two_spheres();
    io::write_mat(dir.file("s.mat"), s, ContactGraph::build(s, 1e-9), s.box, io::ExportMetadata{});
    MatFile m(dir.file("s.mat"));
    ASSERT_NE(m.mat, nullptr);
    matvar_t* P = m.read("P");
    ASSERT_NE(P, nullptr);
    EXPECT_EQ(P->dims[1], 5u);
    const auto* pd = static_cast<const double*>(P->data);
    EXPECT_EQ(std::vector<double>(pd, pd + 10), (std::vector<double>{1, 2, 2, 4, 2, 2, 1, 1, 1, 1}));
    matvar_t* C = m.read("C");
    ASSERT_NE(C, nullptr);
    EXPECT_EQ(C->dims[0], 8u);
    matvar_t* params = m.read("params");
    ASSERT_NE(params, nullptr);
    EXPECT_EQ(scalar_field(params, "depth"), 10.0);
    EXPECT_EQ(Mat_VarGetStructFieldByName(params, "seed", 0), nullptr);  // unknown: absent
    EXPECT_EQ(Mat_VarGetStructFieldByName(params, "distribution", 0), nullptr);

    const Packing d = three_discs(std::numeric_limits<double>::infinity());
    io::write_mat(dir.file("d.mat"), d, ContactGraph::build(d, 1e-9), d.box, metadata());
    MatFile open(dir.file("d.mat"));
    matvar_t* dp = open.read("params");
    ASSERT_NE(dp, nullptr);
    EXPECT_EQ(scalar_field(dp, "height"), std::numeric_limits<double>::infinity());
}

TEST(ExportFormats, AnEmptyPackingIsWrittenInEveryFormat) {
    TempDir dir;
    Packing p;
    p.box = Container{10.0, 8.0};
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    for (const auto format : {io::ExportFormat::Mat, io::ExportFormat::Xyz, io::ExportFormat::Lammps, io::ExportFormat::Vtp})
        io::write_export(format, dir.file(io::export_file_name(format)), p, g, p.box, metadata());
    EXPECT_EQ(dir.listing(), (std::vector<std::string>{"packing.data", "packing.mat", "packing.vtp", "packing.xyz"}));
    EXPECT_EQ(slurp(dir.file("packing.xyz")).substr(0, 2), "0\n");
    MatFile m(dir.file("packing.mat"));
    ASSERT_NE(m.mat, nullptr);
    matvar_t* C = m.read("C");
    ASSERT_NE(C, nullptr);
    EXPECT_EQ(C->dims[0], 4u);
    const auto a = read_vtp(slurp(dir.file("packing.vtp")));
    ASSERT_EQ(a.size(), 9u);
    for (const auto& array : a) EXPECT_TRUE(array.bytes.empty()) << array.name;
}

// ----------------------------------------------------------------- bad input

TEST(ExportBadInput, UnwritablePathsThrowAndWriteNothing) {
    TempDir dir;
    const Packing p = three_discs();
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    for (const auto format : {io::ExportFormat::Mat, io::ExportFormat::Xyz, io::ExportFormat::Lammps, io::ExportFormat::Vtp}) {
        const std::string missing = dir.file("no/such/dir/p.out");
        expect_input_error([&] { io::write_export(format, missing, p, g, p.box, metadata()); },
                           {"cannot write '" + missing + "'", "No such file"});
        fs::create_directories(dir.file("a-directory"));
        expect_input_error([&] { io::write_export(format, dir.file("a-directory"), p, g, p.box, metadata()); },
                           {"cannot write '" + dir.file("a-directory") + "'"});
        EXPECT_EQ(dir.listing(), std::vector<std::string>{"a-directory"}) << io::export_format_name(format);
        EXPECT_TRUE(fs::is_empty(dir.file("a-directory")));
    }
}

TEST(ExportBadInput, AGraphOfAnotherPackingIsRefused) {
    TempDir dir;
    const Packing p = three_discs();
    const Packing s = two_spheres();
    for (const auto format : {io::ExportFormat::Mat, io::ExportFormat::Xyz, io::ExportFormat::Lammps, io::ExportFormat::Vtp}) {
        expect_input_error(
            [&] { io::write_export(format, dir.file("p"), p, ContactGraph::build(s, 1e-9), p.box, metadata()); },
            {"contact graph (2 particles, dimension 3)", "(3 particles, dimension 2)"});
    }
    EXPECT_TRUE(dir.listing().empty());
}

TEST(ExportBadInput, ABoxOfAnotherDimensionIsRefused) {
    TempDir dir;
    const Packing p = three_discs();  // no z
    Container box3 = p.box;
    box3.dimension = 3;
    box3.depth = 10.0;
    for (const auto format : {io::ExportFormat::Mat, io::ExportFormat::Xyz, io::ExportFormat::Lammps, io::ExportFormat::Vtp})
        expect_input_error([&] { io::write_export(format, dir.file("p"), p, ContactGraph::build(p, 1e-9), box3, metadata()); },
                           {"cannot write", "not 3D for 3 particles"});
    EXPECT_TRUE(dir.listing().empty());
}

TEST(ExportCli, WritesEachFormatToItsDefaultNameOrOut) {
    const fs::path folder = pourpack::testing::generate_small_packing("export");
    for (const char* to : {"mat", "xyz", "lammps", "vtp"}) {
        const auto r = run_cli("export", "export " + folder.string() + " --to " + to);
        EXPECT_EQ(r.status, 0) << r.err;
        const fs::path file = folder / io::export_file_name(io::parse_export_format(to));
        EXPECT_TRUE(fs::exists(file)) << file;
        EXPECT_NE(r.out.find(file.string() + ": "), std::string::npos) << r.out;
        EXPECT_NE(r.out.find(" discs, "), std::string::npos) << r.out;
    }
    const fs::path out = folder.parent_path() / "elsewhere.xyz";
    const auto r = run_cli("export", "export " + folder.string() + " --to xyz --quiet --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(slurp(out), slurp(folder / "packing.xyz"));
}

TEST(ExportCli, GenerateWritesTheFormatsItIsAskedForAsExportWould) {
    // `generate --format csv,mat,...` writes the same files that `export`
    // writes from the finished folder, byte for byte.
    const TempDir tmp;
    const fs::path a = tmp.path() / "generated", b = tmp.path() / "exported";
    const std::string common = " --width 60 --height 40 --radius 2:3 --seed 5 --quiet";
    auto r = run_cli("export", "generate" + common + " --format csv,mat,xyz,lammps,vtp --out " + a.string());
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_cli("export", "generate" + common + " --out " + b.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(a / "particles.csv"), slurp(b / "particles.csv"));
    for (const char* to : {"mat", "xyz", "lammps", "vtp"}) {
        const std::string name = io::export_file_name(io::parse_export_format(to));
        EXPECT_FALSE(fs::exists(b / name)) << name;
        r = run_cli("export", "export " + b.string() + " --to " + to + " --quiet");
        ASSERT_EQ(r.status, 0) << r.err;
        ASSERT_TRUE(fs::exists(a / name)) << name;
        EXPECT_EQ(slurp(a / name), slurp(b / name)) << name;
    }
    // Bad lists: an unknown name, or no csv/npy of the folder's own.
    for (const char* bad : {"csv,pdf", "mat,vtp"}) {
        const fs::path out = tmp.path() / "bad";
        r = run_cli("export", "generate" + common + " --format " + bad + " --out " + out.string());
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out)) << bad;
    }
}

TEST(ExportCli, BadInputIsOneLineExitTwoAndNothingWritten) {
    const fs::path folder = pourpack::testing::generate_small_packing("export");
    const fs::path out = folder.parent_path() / "bad-out.mat";
    pourpack::testing::expect_bad_cli_cases("export", "export", "--out " + out.string(),
                                            {
                                                {folder.string() + " --to matlab", "'matlab'"},
                                                {folder.string() + " --to ''", "--to: unknown export format ''"},
                                                {folder.string(), "--to"},
                                                {(folder / "missing").string() + " --to mat", "missing"},
                                            },
                                            out);
    // An --out that cannot be written.
    for (const char* to : {"mat", "xyz", "lammps", "vtp"}) {
        const std::string bad = (folder / "no-such-dir" / "x").string();
        const auto r = run_cli("export", "export " + folder.string() + " --to " + to + " --out " + bad);
        EXPECT_EQ(r.status, 2) << to;
        EXPECT_NE(r.err.find("cannot write '" + bad + "'"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(folder / "no-such-dir"));
    }
    // An incomplete run (no summary.json) is refused, and nothing is written.
    fs::remove(folder / "summary.json");
    const auto r = run_cli("export", "export " + folder.string() + " --to vtp");
    EXPECT_EQ(r.status, 2);
    EXPECT_FALSE(fs::exists(folder / "packing.vtp"));
}

// A pid that ran and is gone: a child that exited and was reaped.
pid_t dead_pid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

TEST(ExportCli, RemovesTheTemporariesOfKilledRunsAndKeepsLiveOnes) {
    // As every output folder (pourpack/output_folder.hpp): the hidden
    // temporaries of writers that are gone are removed, a running one's stay.
    const fs::path folder = pourpack::testing::generate_small_packing("export");
    const TempDir elsewhere;
    const std::string dead = ".tmp." + std::to_string(dead_pid());
    const std::string live = ".tmp." + std::to_string(::getpid());
    for (const fs::path& dir : {folder, elsewhere.path()})
        for (const std::string& name : {".packing.xyz" + dead, ".packing.vtp" + dead, ".packing.mat" + live}) {
            std::ofstream(dir / name) << "partial";
            ASSERT_TRUE(fs::exists(dir / name));
        }
    auto r = run_cli("export", "export " + folder.string() + " --to xyz --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(folder / "packing.xyz"));
    EXPECT_FALSE(fs::exists(folder / (".packing.xyz" + dead)));
    EXPECT_FALSE(fs::exists(folder / (".packing.vtp" + dead)));
    EXPECT_TRUE(fs::exists(folder / (".packing.mat" + live)));
    // With --out, in the folder of the file written.
    const fs::path out = elsewhere.path() / "p.vtp";
    r = run_cli("export", "export " + folder.string() + " --to vtp --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_FALSE(fs::exists(elsewhere.path() / (".packing.xyz" + dead)));
    EXPECT_FALSE(fs::exists(elsewhere.path() / (".packing.vtp" + dead)));
    EXPECT_TRUE(fs::exists(elsewhere.path() / (".packing.mat" + live)));
}

}  // namespace
