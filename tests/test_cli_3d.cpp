// The `pourpack` program on spheres (SPEC section 6): the files of a 3D run,
// their round trips through every reader, reproducibility, and bad 3D input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using Result = pourpack::testing::CliResult;
using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("cli3d", name); }
Result run(const std::string& args) { return pourpack::testing::run_cli("cli3d", args); }

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "summary.json")); }

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

TEST(Cli3D, GenerateWritesSphereFiles) {
    const fs::path d = scratch("pile");
    const Result g = run("generate --dim 3 --width 12 --depth 10 --count 800 --radius 0.5:1 --seed 4 --quiet --out " +
                         d.string());
    ASSERT_EQ(g.status, 0) << g.err;
    const auto s = summary(d);
    EXPECT_EQ(s["dimension"].get<int>(), 3);
    EXPECT_EQ(s["parameters"]["width"].get<double>(), 12.0);
    EXPECT_EQ(s["parameters"]["depth"].get<double>(), 10.0);
    EXPECT_TRUE(s["parameters"]["height"].is_null());
    EXPECT_EQ(s["n"].get<int>(), 800);
    EXPECT_TRUE(s.contains("balances"));
    for (const char* w : {"floor", "left", "right", "front", "back", "lid"}) EXPECT_TRUE(s["wall_contacts"].contains(w)) << w;
    EXPECT_GT(s["wall_contacts"]["back"].get<int>(), 0);
    EXPECT_EQ(s["wall_contacts"]["lid"].get<int>(), 0);

    const std::string csv = slurp(d / "particles.csv");
    EXPECT_EQ(first_line(csv), "id,x,y,z,r");
    std::size_t rows = 0;
    std::istringstream lines(csv);
    for (std::string line; std::getline(lines, line);) ++rows;
    EXPECT_EQ(rows, 801u);
    const std::string mtx = slurp(d / "contacts.mtx");
    EXPECT_NE(mtx.find("% pourpack: 800 spheres, nodes 801..806 = floor,left,right,front,back,lid"), std::string::npos);
    EXPECT_NE(mtx.find("\n806 806 "), std::string::npos);
    // The dense matrix has n + 6 rows of n + 6 entries and the R column.
    const std::string dense = slurp(d / "connectivity.txt");
    std::istringstream dl(dense);
    std::string row;
    std::size_t dense_rows = 0;
    while (std::getline(dl, row)) {
        std::istringstream cells(row);
        std::size_t k = 0;
        for (std::string c; cells >> c;) ++k;
        EXPECT_EQ(k, 807u);
        ++dense_rows;
        if (k != 807u) break;
    }
    EXPECT_EQ(dense_rows, 806u);

    const Result a = run("analyze " + d.string());
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_NE(a.out.find("spheres                    800"), std::string::npos) << a.out;
    EXPECT_NE(a.out.find("4/3 pi sum r^3"), std::string::npos) << a.out;
}

TEST(Cli3D, SameSeedGivesByteIdenticalFilesAndNpyMatchesCsv) {
    const fs::path a = scratch("same-a"), b = scratch("same-b");
    const std::string args = "generate --dim 3 --width 10 --count 600 --mixture 0.5:0.7,1:0.3 --seed 11 --quiet --format both --out ";
    ASSERT_EQ(run(args + a.string()).status, 0);
    ASSERT_EQ(run(args + b.string()).status, 0);
    for (const char* f : {"particles.csv", "contacts.mtx", "particles.npy", "contacts.npy", "connectivity.txt"})
        EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
    // particles.npy is (n, 5): id, x, y, z, r.
    const std::string npy = slurp(a / "particles.npy");
    EXPECT_NE(npy.find("'shape': (600, 5)"), std::string::npos) << npy.substr(0, 128);

    // The same analysis from the npy files alone as from the CSV files.
    const fs::path n = scratch("same-npy");
    fs::create_directories(n);
    for (const char* f : {"particles.npy", "contacts.npy", "summary.json"}) fs::copy_file(a / f, n / f);
    const Result from_csv = run("analyze " + a.string());
    const Result from_npy = run("analyze " + n.string());
    ASSERT_EQ(from_csv.status, 0) << from_csv.err;
    ASSERT_EQ(from_npy.status, 0) << from_npy.err;
    EXPECT_EQ(from_csv.out, from_npy.out);
}

TEST(Cli3D, TheLidStopsFillingAndSpheresStayUnderIt) {
    const fs::path d = scratch("lid");
    ASSERT_EQ(run("generate --dim 3 --width 8 --height 6 --radius 1 --max-failures 50 --seed 2 --quiet --out " + d.string()).status, 0);
    const auto s = summary(d);
    EXPECT_EQ(s["parameters"]["height"].get<double>(), 6.0);
    EXPECT_GT(s["discards"].get<int>(), 49);
    EXPECT_LE(s["top"].get<double>(), 6.0);
    EXPECT_GT(s["packing_fraction"].get<double>(), 0.35);
}

TEST(Cli3D, BadSphereInputExitsTwoNamingTheValue) {
    const fs::path d = scratch("bad");
    pourpack::testing::expect_bad_cli_cases("cli3d", "generate", "--count 100 --out " + d.string(),
                                            {
                                                {"--dim 4", "4"},
                                                {"--dim 3 --width 10 --depth 0", "0"},
                                                {"--dim 3 --width 10 --depth -2", "-2"},
                                                {"--dim 3 --width 10 --depth 1.5 --radius 1", "depth"},
                                                {"--width 10 --depth 10 --radius 1", "--depth"},
                                                {"--dim 3 --width 10 --mixture 1:1 --by area", "area"},
                                                {"--width 100 --mixture 1:1 --by volume", "volume"},
                                                {"--dim 3 --width 3.9 --radius 1 --periodic", "3.9"},
                                                {"--dim 3 --width 10 --depth 4 --radius 1 --periodic", "4"},
                                                {"--dim 3 --width 10 --radius 1 --method step --trace 3", "exact"},
                                                {"--dim 3 --width 10 --radius 1 --method step --periodic", "--periodic"},
                                                {"--dim 3 --width 10 --radius 1 --method step --neck 0.1", "0.1"},
                                            },
                                            d);
}

TEST(Cli3D, SteppedMethodRunsAndAgreesInTheMean) {
    const fs::path e = scratch("exact"), s = scratch("step");
    const std::string args = "generate --dim 3 --width 8 --count 200 --radius 1 --seed 3 --quiet --out ";
    ASSERT_EQ(run(args + e.string()).status, 0);
    const Result r = run(args + s.string() + " --method step --dy 0.01");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(summary(s)["parameters"]["method"].get<std::string>(), "step");
    // Same draws, nearly the same landings: the piles reach about the same top.
    EXPECT_NEAR(summary(s)["top"].get<double>(), summary(e)["top"].get<double>(), 1.0);
}

TEST(Cli3D, VolumeFractionsOfAMixture) {
    // 2:1 radii, half the volume each: 8 small spheres for every large one.
    const fs::path d = scratch("volume");
    ASSERT_EQ(run("generate --dim 3 --width 30 --count 9000 --mixture 0.5:1,1:1 --by volume --seed 5 --quiet --no-dense --out " +
                  d.string()).status,
              0);
    const std::string csv = slurp(d / "particles.csv");
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    std::size_t small = 0, large = 0;
    while (std::getline(lines, line)) (line.substr(line.rfind(',') + 1) == "0.5" ? small : large)++;
    ASSERT_EQ(small + large, 9000u);
    // Expected 8000 : 1000; binomial sd of the large count ~ 30.
    EXPECT_NEAR(static_cast<double>(large), 1000.0, 150.0);
}

TEST(Cli3D, CylinderRunKeepsItsSpheresInsideAndValidates) {
    // issue 16: a vertical cylinder of radius 4 about (4, 4); its wall is node n+2.
    const fs::path d = scratch("cylinder");
    const Result g = run("generate --dim 3 --container cylinder --cyl-radius 4 --height 14 --radius 0.5:1 --seed 3 "
                         "--quiet --out " + d.string());
    ASSERT_EQ(g.status, 0) << g.err;
    const auto s = summary(d);
    EXPECT_EQ(s["parameters"]["container"], "cylinder");
    EXPECT_EQ(s["parameters"]["cyl_radius"].get<double>(), 4.0);
    EXPECT_EQ(s["parameters"]["width"].get<double>(), 8.0);
    EXPECT_EQ(s["parameters"]["depth"].get<double>(), 8.0);
    EXPECT_GT(s["wall_contacts"]["cylinder"].get<int>(), 0);
    EXPECT_FALSE(s["wall_contacts"].contains("left"));
    EXPECT_FALSE(s["wall_contacts"].contains("front"));
    // Every centre within 4 - r of the axis, and the wall's contacts are
    // exactly the spheres at 4 - r (the matrix's node n+2).
    std::istringstream csv(slurp(d / "particles.csv"));
    std::string line;
    std::getline(csv, line);
    std::size_t n = 0, touching = 0;
    while (std::getline(csv, line)) {
        double id, x, y, z, r;
        char c;
        std::istringstream(line) >> id >> c >> x >> c >> y >> c >> z >> c >> r;
        const double gap = 4.0 - r - std::hypot(x - 4.0, y - 4.0);
        EXPECT_GE(gap, -1e-9) << line;
        EXPECT_GE(z, r - 1e-12) << line;
        touching += gap <= 1e-6 * 0.5 ? 1 : 0;
        ++n;
    }
    EXPECT_EQ(touching, s["wall_contacts"]["cylinder"].get<std::size_t>());
    const std::string mtx = slurp(d / "contacts.mtx");
    const std::string wall_node = std::to_string(n + 2) + " ";
    std::size_t rows = 0;
    for (std::size_t at = mtx.find("\n" + wall_node); at != std::string::npos; at = mtx.find("\n" + wall_node, at + 1))
        ++rows;
    EXPECT_EQ(rows, touching);
    const Result v = run("validate " + d.string());
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    // The same run again: the same bytes.
    const fs::path d2 = scratch("cylinder2");
    ASSERT_EQ(run("generate --dim 3 --container cylinder --cyl-radius 4 --height 14 --radius 0.5:1 --seed 3 --quiet "
                  "--out " + d2.string()).status, 0);
    EXPECT_EQ(slurp(d / "particles.csv"), slurp(d2 / "particles.csv"));
}

TEST(Cli3D, BadCylinderInputExitsTwoNamingTheValue) {
    const fs::path d = scratch("badcyl");
    pourpack::testing::expect_bad_cli_cases("cli3d", "generate", "--count 50 --out " + d.string(),
                                            {
                                                {"--container cylinder --cyl-radius 5", "--dim 3"},
                                                {"--dim 3 --container tube", "tube"},
                                                {"--dim 3 --container cylinder", "--cyl-radius"},
                                                {"--dim 3 --cyl-radius 5 --radius 1", "--container cylinder"},
                                                {"--dim 3 --container cylinder --cyl-radius 0.9 --radius 1", "0.9"},
                                                {"--dim 3 --container cylinder --cyl-radius -3 --radius 1", "-3"},
                                                {"--dim 3 --container cylinder --cyl-radius inf --radius 1", "inf"},
                                                {"--dim 3 --container cylinder --cyl-radius 5 --radius 1 --periodic", "periodic"},
                                                {"--dim 3 --container cylinder --cyl-radius 5 --radius 1 --method step", "step"},
                                                {"--dim 3 --container cylinder --cyl-radius 5 --radius 1 --depth 10", "10"},
                                                {"--dim 3 --container cylinder --cyl-radius 5 --radius 1 --trace 2", "trace"},
                                            },
                                            d);
}

TEST(Cli3D, CylinderSummaryThatDoesNotAddUpIsRefused) {
    const fs::path d = scratch("cylsum");
    ASSERT_EQ(run("generate --dim 3 --container cylinder --cyl-radius 3 --height 8 --radius 1 --seed 1 --quiet --out " +
                  d.string()).status, 0);
    auto s = summary(d);
    s["parameters"]["cyl_radius"] = 2.5;  // the width says 3
    { std::ofstream(d / "summary.json") << s.dump(); }
    const Result v = run("validate " + d.string());
    EXPECT_EQ(v.status, 2);
    EXPECT_NE(v.err.find("2.5"), std::string::npos) << v.err;
    s["parameters"]["cyl_radius"] = 3;
    s["parameters"]["container"] = "sphere";
    { std::ofstream(d / "summary.json") << s.dump(); }
    const Result w = run("validate " + d.string());
    EXPECT_EQ(w.status, 2);
    EXPECT_NE(w.err.find("sphere"), std::string::npos) << w.err;
}
