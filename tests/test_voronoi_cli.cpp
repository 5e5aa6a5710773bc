// `pourpack voronoi` and validate's check of its files, through the real program.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"

using namespace pourpack::testing;
namespace fs = std::filesystem;

namespace {

std::size_t lines(const fs::path& p) {
    const std::string s = slurp(p);
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

void expect_tessellated(const fs::path& dir, std::size_t n, bool interior = true) {
    ASSERT_TRUE(fs::exists(dir / "voronoi.csv"));
    ASSERT_TRUE(fs::exists(dir / "cells.csv"));
    ASSERT_TRUE(fs::exists(dir / "voronoi.json"));
    EXPECT_EQ(lines(dir / "voronoi.csv"), n + 1);
    const auto j = nlohmann::json::parse(slurp(dir / "voronoi.json"));
    EXPECT_LT(j.at("tiling").at("relative_error").get<double>(), 1e-9);
    EXPECT_EQ(j.at("contacts").at("fraction_shared").get<double>(), 1.0);
    EXPECT_EQ(j.at("contacts").at("pairs"), j.at("contacts").at("shared"));
    if (interior) {
        EXPECT_GT(j.at("interior_n").get<std::size_t>(), 0u);
    }
    const CliResult v = run_cli("voronoi_cli", "validate " + dir.string());
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("ok    voronoi"), std::string::npos) << v.out;
}

}  // namespace

TEST(VoronoiCli, DiscsAreTessellatedAndValidated) {
    const fs::path dir = generate_small_packing("voronoi_cli");
    const CliResult r = run_cli("voronoi_cli", "voronoi " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("interior neighbours"), std::string::npos) << r.out;
    const auto n = nlohmann::json::parse(slurp(dir / "summary.json")).at("n").get<std::size_t>();
    expect_tessellated(dir, n);
    EXPECT_EQ(slurp(dir / "cells.csv").substr(0, 22), "id,edge,neighbour,x,y\n");

    // --json prints the file's document.
    const CliResult j = run_cli("voronoi_cli", "voronoi " + dir.string() + " --json");
    ASSERT_EQ(j.status, 0) << j.err;
    EXPECT_EQ(nlohmann::json::parse(j.out), nlohmann::json::parse(slurp(dir / "voronoi.json")));

    // A measure doubled: validate fails on the tiling (and names the check).
    std::string text = slurp(dir / "voronoi.csv");
    const std::size_t row = text.find('\n') + 1, comma = text.find(',', row) + 1;
    text.replace(comma, text.find(',', comma) - comma, "1e3");
    spit(dir / "voronoi.csv", text);
    const CliResult bad = run_cli("voronoi_cli", "validate " + dir.string());
    EXPECT_EQ(bad.status, 1) << bad.out;
    EXPECT_NE(bad.out.find("FAIL  voronoi"), std::string::npos) << bad.out;
}

TEST(VoronoiCli, SpheresPeriodicAndWalls) {
    for (const std::string extra : {"", " --periodic"}) {
        const fs::path dir = scratch("voronoi_cli", "spheres" + std::string(extra.empty() ? "" : "-periodic"));
        const CliResult g = run_cli("voronoi_cli", "generate --dim 3 --width 8 --height 8 --radius 0.5:1 --count 150 --seed 2 --quiet" +
                                                        extra + " --out " + dir.string());
        ASSERT_EQ(g.status, 0) << g.err;
        const CliResult r = run_cli("voronoi_cli", "voronoi " + dir.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const auto n = nlohmann::json::parse(slurp(dir / "summary.json")).at("n").get<std::size_t>();
        EXPECT_GT(n, 100u);
        expect_tessellated(dir, n, /*interior=*/false);  // the box is within 4 Rmax of a wall everywhere
        EXPECT_EQ(slurp(dir / "cells.csv").substr(0, 24), "id,face,neighbour,x,y,z\n");
    }
}

TEST(VoronoiCli, BadInputIsOneLineAndWritesNothing) {
    const fs::path dir = generate_small_packing("voronoi_cli_bad");
    for (const std::string zone : {"-1", "abc", "2e6"}) {
        const CliResult r = run_cli("voronoi_cli_bad", "voronoi " + dir.string() + " --zone " + zone);
        EXPECT_EQ(r.status, 2) << zone;
        EXPECT_NE(r.err.find(zone), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(dir / "voronoi.csv"));
        EXPECT_FALSE(fs::exists(dir / "cells.csv"));
    }
    const CliResult missing = run_cli("voronoi_cli_bad", "voronoi " + (dir / "nothing").string());
    EXPECT_EQ(missing.status, 2);
}

TEST(VoronoiCli, PicturesAndPlot) {
    const fs::path dir = generate_small_packing("voronoi_cli_pictures");
    const fs::path png = dir / "cells.png", svg = dir / "cells.svg", plot = dir / "hist.png";
    CliResult r = run_cli("voronoi_cli_pictures", "render " + dir.string() + " --voronoi --out " + png.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
    r = run_cli("voronoi_cli_pictures", "render " + dir.string() + " --voronoi --color neighbours --out " + svg.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
    r = run_cli("voronoi_cli_pictures", "plot " + dir.string() + " --what voronoi --out " + plot.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(plot).substr(1, 3), "PNG");
    // A bad colouring or a slice of discs: one line, exit 2, no picture.
    for (const std::string bad : {"--color radius", "--slice z=3"}) {
        const fs::path out = dir / "bad.png";
        r = run_cli("voronoi_cli_pictures", "render " + dir.string() + " --voronoi " + bad + " --out " + out.string());
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
}
