// The commands on a cylindrical container (issue 16): the exact volume of a
// sphere in a coaxial cylinder and slab against closed forms and an
// independent integration, the interior window and the radial profile of
// analyze on hand-built packings (a column on the axis, a ring against the
// wall) and on poured ones, and what analyze, plot, render, voronoi, export
// and percolate write for a cylinder.
#include <gtest/gtest.h>
#include <matio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "pourpack/analysis.hpp"
#include "pourpack/contacts.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace pourpack;

namespace {

constexpr double kPi = std::numbers::pi;

using Result = pourpack::testing::CliResult;
using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("cylcmd", name); }
Result run(const std::string& args) { return pourpack::testing::run_cli("cylcmd", args); }
nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(slurp(file)); }

Container cylinder(double rc, double height) {
    Container c{2.0 * rc, height, 2.0 * rc, 3};
    c.cylinder = true;
    c.cyl_radius = rc;
    return c;
}

AnalysisResult analyse(const Packing& p, AnalysisOptions o = {}) {
    PackingAnalysis a(o);
    a.compute(p, ContactGraph::build(p, 1e-9));
    return a.result();
}

// Independent of the library's lens areas and quadrature: the volume of the
// sphere (e from the axis, radius r, centre height zc) inside the coaxial
// cylinder of radius R and the slab [z0, z1], in cylindrical coordinates
// about the axis. At radius rho in the section of radius s(z), the angle
// the section covers is 2 acos((rho^2 + e^2 - s^2) / (2 rho e)) (clamped); the
// double integral over z and rho by the midpoint rule on n x n points.
double polar_volume(double e, double r, double zc, double R, double z0, double z1, int n) {
    const double lo = std::max(z0, zc - r), hi = std::min(z1, zc + r);
    if (!(hi > lo)) return 0.0;
    const double rho_hi = std::min(R, e + r), rho_lo = std::max(0.0, e - r);
    if (!(rho_hi > rho_lo)) return 0.0;
    const double hz = (hi - lo) / n, hr = (rho_hi - rho_lo) / n;
    double v = 0.0;
    for (int i = 0; i < n; ++i) {
        const double u = lo + (i + 0.5) * hz - zc;
        const double s2 = r * r - u * u;
        if (!(s2 > 0.0)) continue;
        for (int k = 0; k < n; ++k) {
            const double rho = rho_lo + (k + 0.5) * hr;
            double angle = 0.0;
            if (e == 0.0) angle = rho * rho < s2 ? 2.0 * kPi : 0.0;
            else angle = 2.0 * std::acos(std::clamp((rho * rho + e * e - s2) / (2.0 * rho * e), -1.0, 1.0));
            v += rho * angle;
        }
    }
    return v * hz * hr;
}

// The lines of a CSV file after its header.
std::vector<std::string> csv_rows(const fs::path& file, std::string& header) {
    std::istringstream in(slurp(file));
    std::vector<std::string> rows;
    std::getline(in, header);
    for (std::string line; std::getline(in, line);) rows.push_back(line);
    return rows;
}

// A poured cylinder (seed s) into dir, with its analysis.json.
nlohmann::json poured(const fs::path& dir, double rc, double height, int seed) {
    const Result g = run("generate --dim 3 --container cylinder --cyl-radius " + std::to_string(rc) +
                         " --radius 1 --height " + std::to_string(height) + " --seed " + std::to_string(seed) +
                         " --quiet --out " + dir.string());
    EXPECT_EQ(g.status, 0) << g.err;
    const Result a = run("analyze " + dir.string() + " --json");
    EXPECT_EQ(a.status, 0) << a.err;
    return json_of(dir / "analysis.json");
}

}  // namespace

// ---- sphere_cylinder_volume ----------------------------------------------

TEST(SphereCylinderVolume, WhollyInsideIsTheSphereOrItsSlabCut) {
    const double c[3] = {3.0, 4.0, 5.0};
    // On the axis, and off it but wholly inside: 4/3 pi r^3.
    EXPECT_DOUBLE_EQ(sphere_cylinder_volume(c, 1.5, 3.0, 4.0, 2.0, -100, 100), 4.0 / 3.0 * kPi * 3.375);
    EXPECT_DOUBLE_EQ(sphere_cylinder_volume(c, 1.0, 2.5, 4.0, 1.5, -100, 100), 4.0 / 3.0 * kPi);
    // The slab through the centre: half; a cap of height h = 0.5: pi h^2 (3r - h) / 3.
    EXPECT_NEAR(sphere_cylinder_volume(c, 1.0, 3.0, 4.0, 2.0, 5.0, 100), 2.0 / 3.0 * kPi, 1e-15);
    EXPECT_NEAR(sphere_cylinder_volume(c, 1.0, 3.0, 4.0, 2.0, 5.5, 100), kPi * 0.25 * 2.5 / 3.0, 1e-15);
    // Wholly outside, and an empty slab.
    EXPECT_EQ(sphere_cylinder_volume(c, 1.0, 0.0, 0.0, 2.0, -100, 100), 0.0);
    EXPECT_EQ(sphere_cylinder_volume(c, 1.0, 3.0, 4.0, 2.0, 7.0, 9.0), 0.0);
}

TEST(SphereCylinderVolume, CoaxialThinCylinderIsTheSphereLessItsNapkinRing) {
    // A sphere of radius r on the axis of a cylinder of radius a < r: the
    // sphere less the napkin ring outside, 4/3 pi (r^3 - (r^2 - a^2)^(3/2)).
    const double c[3] = {0.0, 0.0, 0.0};
    for (const double a : {0.1, 0.5, 0.9, 0.999}) {
        const double expected = 4.0 / 3.0 * kPi * (1.0 - std::pow(1.0 - a * a, 1.5));
        EXPECT_NEAR(sphere_cylinder_volume(c, 1.0, 0.0, 0.0, a, -2, 2), expected, 1e-12 * expected) << a;
    }
}

TEST(SphereCylinderVolume, SphereOnTheWallAgreesWithAnIndependentIntegration) {
    // Centred on the wall of a cylinder of radius 6: a little less than half
    // inside (the wall curves towards the inside), as the polar integration gives.
    const double R = 6.0, r = 1.0;
    const double c[3] = {R, 0.0, 0.0};
    const double v = sphere_cylinder_volume(c, r, 0.0, 0.0, R, -5, 5);
    const double check = polar_volume(R, r, 0.0, R, -5, 5, 3000);
    EXPECT_NEAR(v, check, 2e-6 * v);
    EXPECT_LT(v, 2.0 / 3.0 * kPi);
    EXPECT_GT(v, 0.45 * 4.0 / 3.0 * kPi);
    // Straddling and cut by the slab too.
    const double d[3] = {5.4, 0.3, 2.0};
    const double e = std::hypot(5.4, 0.3);
    const double v2 = sphere_cylinder_volume(d, r, 0.0, 0.0, R, 1.7, 10);
    EXPECT_NEAR(v2, polar_volume(e, r, 2.0, R, 1.7, 10, 3000), 2e-6 * v2);
    // Additive in z: the slab split at any height gives the same total.
    for (const double zm : {1.9, 2.0, 2.4, 2.99})
        EXPECT_NEAR(sphere_cylinder_volume(d, r, 0.0, 0.0, R, 1.7, zm) + sphere_cylinder_volume(d, r, 0.0, 0.0, R, zm, 10),
                    v2, 1e-13 * v2);
}

// ---- the window and the radial profile on hand-built packings ---------------

TEST(CylinderAnalysis, ColumnOnTheAxisHasTheHandComputedWindow) {
    // L touching spheres of radius 1 on the axis of a cylinder of radius 1.5,
    // lid at 2L. Zone 0.25: the window is the cylinder of radius 1.25 from
    // z = 0.25 to 2L - 0.25 (the one column of the surface is the lid's height);
    // it holds the spheres but the caps of height 0.25 under the first and over
    // the last.
    const int L = 10;
    Packing p;
    p.box = cylinder(1.5, 2.0 * L);
    for (int k = 0; k < L; ++k) p.push_back(1.5, 1.5, 1.0 + 2.0 * k, 1.0);
    AnalysisOptions o;
    o.zone = 0.25;
    const AnalysisResult a = analyse(p, o);
    EXPECT_TRUE(a.cylinder);
    EXPECT_EQ(a.cyl_radius, 1.5);
    EXPECT_DOUBLE_EQ(a.window_radius, 1.25);
    EXPECT_DOUBLE_EQ(a.window[4], 0.25);
    EXPECT_DOUBLE_EQ(a.window[5], 2.0 * L - 0.25);
    const double cap = kPi * 0.25 * 0.25 * (3.0 - 0.25) / 3.0;
    const double expected = (L * 4.0 / 3.0 * kPi - 2.0 * cap) / (kPi * 1.25 * 1.25 * (2.0 * L - 0.5));
    EXPECT_NEAR(a.packing_fraction_interior, expected, 1e-14);
    // The whole packing fraction over the cylinder's own volume, not its box's.
    EXPECT_NEAR(a.packing_fraction, L * 4.0 / 3.0 / (1.5 * 1.5 * 2.0 * L), 1e-14);
    EXPECT_NEAR(a.packing_fraction_union, a.packing_fraction - (L - 1) * lens_volume(1, 1, 2) / (kPi * 2.25 * 2 * L), 1e-14);
    // No wall contacts but the floor and the lid.
    EXPECT_EQ(a.wall_contacts, (WallCounts{1, 0, 0, 0, 0, 1}));
    // The radial profile: bins of 0.25 out to the axis; the centres at 1.5
    // from the wall (the last bin), the spheres' volume only within 1 of the axis.
    ASSERT_EQ(a.radial_profile.size(), 6u);
    EXPECT_EQ(a.radial_profile.back().count, static_cast<std::size_t>(L));
    EXPECT_EQ(a.radial_profile.back().mean_coordination, (2.0 * L - 2.0) / L);
    EXPECT_EQ(a.radial_profile[0].packing_fraction, 0.0);
    EXPECT_EQ(a.radial_profile[1].packing_fraction, 0.0);
    // Annulus [0.75, 1] from the axis (distance [0.5, 0.75)): each whole sphere
    // puts its napkin-ring difference there; the slab's caps (within 0.661 of
    // the axis) do not reach it.
    const auto inside = [](double a_) { return 4.0 / 3.0 * kPi * (1.0 - std::pow(std::max(0.0, 1.0 - a_ * a_), 1.5)); };
    const double ring = L * (inside(1.0) - inside(0.75)) / (kPi * (1.0 - 0.5625) * (2.0 * L - 0.5));
    EXPECT_NEAR(a.radial_profile[2].packing_fraction, ring, 1e-12);
    // The wall profiles: against the distance to the nearest of floor and
    // curved wall, Region(d) the cylinder of radius 1.5 - d from d to the
    // window's top. Out to the axis the bands add up to all the sphere volume
    // below the top: the spheres less the last one's cap of 0.25.
    ASSERT_EQ(a.profiles.size(), 3u);  // bins of 0.5 out to 1.5
    const double top = a.window[5];
    const auto region = [&](double d) { return kPi * (1.5 - d) * (1.5 - d) * (top - d); };
    double volume = 0.0;
    std::size_t centres = 0;
    for (const ProfileBin& b : a.profiles) {
        volume += b.packing_fraction * (region(b.d_lo) - region(b.d_hi));
        centres += b.count;
    }
    EXPECT_NEAR(volume, L * 4.0 / 3.0 * kPi - cap, 1e-12 * volume);
    EXPECT_EQ(centres, static_cast<std::size_t>(L));
    // Every centre 1.5 from the wall, and the first 1 from the floor: all in [1, 1.5].
    EXPECT_EQ(a.profiles[2].count, static_cast<std::size_t>(L));
    // Nearer than 0.5 to the wall or the floor (the cylinder of radius 1
    // holds every sphere but the first's bottom): only the caps of height 0.5.
    const double cap05 = kPi * 0.25 * (3.0 - 0.5) / 3.0;
    EXPECT_NEAR(a.profiles[0].packing_fraction * (region(0.0) - region(0.5)), cap05, 1e-12);
}

TEST(CylinderAnalysis, RingAgainstTheWallHasItsKnownProfile) {
    // N = 30 spheres on the floor against the wall of a cylinder of radius 10,
    // each touching its two neighbours: r / (Rc - r) = sin(pi / N).
    const int N = 30;
    const double rc = 10.0, sn = std::sin(kPi / N), r = rc * sn / (1.0 + sn), e = rc - r;
    Packing p;
    p.box = cylinder(rc, 50.0);
    for (int k = 0; k < N; ++k) {
        const double t = 2.0 * kPi * k / N;
        p.push_back(rc + e * std::cos(t), rc + e * std::sin(t), r, r);
    }
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    EXPECT_EQ(g.wall_contacts()[static_cast<std::size_t>(Wall::Left)], static_cast<std::size_t>(N));
    const std::vector<std::uint32_t> f = g.coordination();
    const double bin = r / 4.0;
    const std::vector<ProfileBin> prof = radial_profile(p, f, bin, 0.0, 2.0 * r);
    ASSERT_EQ(prof.size(), static_cast<std::size_t>(std::ceil(rc / bin)));
    double volume = 0.0;
    std::size_t counted = 0;
    for (const ProfileBin& b : prof) {
        const double a0 = rc - b.d_lo, a1 = rc - b.d_hi;
        const double v = b.packing_fraction * kPi * (a0 * a0 - a1 * a1) * 2.0 * r;
        volume += v;
        counted += b.count;
        // Nothing beyond 2r from the wall.
        if (b.d_lo >= 2.0 * r) {
            EXPECT_NEAR(b.packing_fraction, 0.0, 1e-13) << b.d_lo;  // the difference of equal sums
        }
        // All the centres at r from the wall, with their two neighbours.
        if (b.count) {
            EXPECT_LE(b.d_lo, r * (1 + 1e-12));
            EXPECT_GT(b.d_hi, r * (1 - 1e-12));
            EXPECT_EQ(b.mean_coordination, 2.0);
        }
        // Each annulus against one sphere's volume there, integrated
        // independently (rotational symmetry: N times one sphere).
        if (b.d_lo < 2.0 * r) {
            const double one = polar_volume(e, r, r, a0, 0, 2 * r, 1500) - polar_volume(e, r, r, a1, 0, 2 * r, 1500);
            EXPECT_NEAR(v, N * one, 2e-4 * N * 4.0 / 3.0 * kPi * r * r * r / 8) << b.d_lo;
        }
    }
    EXPECT_EQ(counted, static_cast<std::size_t>(N));
    EXPECT_NEAR(volume, N * 4.0 / 3.0 * kPi * r * r * r, 1e-12 * volume);
    // The spheres touch the wall: the bins nearest it hold some of them.
    for (int k = 0; k < 4; ++k) EXPECT_GT(prof[static_cast<std::size_t>(k)].packing_fraction, 0.0);
}

TEST(CylinderAnalysis, ABoxKeepsItsWindowAndHasNoRadialProfile) {
    Packing p;
    p.box = Container{10, 10, 10, 3};
    p.push_back(5, 5, 5, 1);
    const AnalysisResult a = analyse(p);
    EXPECT_FALSE(a.cylinder);
    EXPECT_TRUE(a.radial_profile.empty());
    EXPECT_EQ(a.window_radius, 0.0);
}

// ---- poured cylinders through the command line ----------------------------

TEST(CylinderCommands, AnalyzeReportsTheCylinderWindowAndTheRadialProfile) {
    const fs::path d = scratch("rc6");
    const double rc = 6.0;
    const nlohmann::json j = poured(d, rc, 24.0, 3);
    EXPECT_EQ(j["container"], "cylinder");
    EXPECT_EQ(j["cyl_radius"].get<double>(), rc);
    const auto& w = j["window"];
    EXPECT_EQ(w["shape"], "cylinder");
    EXPECT_DOUBLE_EQ(w["radius"].get<double>(), rc - 4.0);
    const double z0 = w["z0"].get<double>(), z1 = w["z1"].get<double>();
    EXPECT_EQ(z0, 4.0);
    EXPECT_GT(z1, 12.0);  // the surface is near the lid of 24: the window is not empty
    EXPECT_GT(j["interior_n"].get<int>(), 0);
    // The walls by their names in a cylinder; no left, right, front or back.
    const auto& walls = j["wall_contacts"];
    EXPECT_EQ(walls.size(), 3u);
    EXPECT_GT(walls["cylinder"].get<int>(), 0);
    EXPECT_GT(walls["floor"].get<int>(), 0);
    EXPECT_TRUE(walls.contains("lid"));
    // The radial profile: bins of Rmax / 4 out to the axis.
    const auto& q = j["radial_profile"];
    const double bin = q["bin_width"].get<double>();
    EXPECT_EQ(bin, 0.25);
    const std::vector<double> dist = q["distance"], eta = q["packing_fraction"], fm = q["mean_coordination"];
    const std::vector<std::size_t> count = q["count"];
    ASSERT_EQ(dist.size(), 24u);
    ASSERT_EQ(eta.size(), dist.size());
    ASSERT_EQ(count.size(), dist.size());
    // Its volume-weighted mean over the window's radius is the window's
    // packing fraction; over the whole radius, the particles' volume in the
    // cylinder and slab (between the window's and the full fraction).
    double inner = 0.0, inner_v = 0.0;
    for (std::size_t k = 0; k < dist.size(); ++k) {
        const double a0 = rc - dist[k], a1 = std::max(0.0, rc - dist[k] - bin);
        const double v = kPi * (a0 * a0 - a1 * a1) * (z1 - z0);
        if (dist[k] >= 4.0 - 1e-12) {
            inner += eta[k] * v;
            inner_v += v;
        }
        // No centre nearer the wall than its radius: the first four bins are empty.
        if (dist[k] + bin <= 1.0 + 1e-12) {
            EXPECT_EQ(count[k], 0u) << dist[k];
        }
    }
    EXPECT_NEAR(inner_v, kPi * 4.0 * (z1 - z0), 1e-9 * inner_v);
    EXPECT_NEAR(inner / inner_v, j["packing_fraction_interior"].get<double>(), 1e-9);
    // So for the wall profiles (distance to the nearest of floor and wall).
    const std::vector<double> p_hi = j["profiles"]["d_hi"];
    const std::vector<std::size_t> p_count = j["profiles"]["count"];
    for (std::size_t k = 0; k < p_hi.size(); ++k)
        if (p_hi[k] <= 1.0 + 1e-12) {
            EXPECT_EQ(p_count[k], 0u) << p_hi[k];
        }
    // The first bin touches the wall: spheres there; the next centres at r.
    EXPECT_GT(eta[0], 0.0);
    EXPECT_GT(count[4], 0u);
    // The same numbers in radial_profile.csv.
    std::string header;
    const std::vector<std::string> rows = csv_rows(d / "radial_profile.csv", header);
    EXPECT_EQ(header, "d_lo,d_hi,packing_fraction,mean_coordination,count");
    ASSERT_EQ(rows.size(), dist.size());
    double d_lo = 0, d_hi = 0, e0 = 0, f0 = 0;
    std::size_t c0 = 0;
    ASSERT_EQ(std::sscanf(rows[4].c_str(), "%lf,%lf,%lf,%lf,%zu", &d_lo, &d_hi, &e0, &f0, &c0), 5);
    EXPECT_EQ(d_lo, dist[4]);
    EXPECT_EQ(d_hi, dist[4] + bin);
    EXPECT_EQ(e0, eta[4]);
    EXPECT_EQ(f0, fm[4]);
    EXPECT_EQ(c0, count[4]);
    // The table says cylinder too.
    const Result t = run("analyze " + d.string());
    ASSERT_EQ(t.status, 0) << t.err;
    EXPECT_NE(t.out.find("window cylinder radius 2 x 4.."), std::string::npos) << t.out;
    const std::size_t at = t.out.find("wall contacts");
    ASSERT_NE(at, std::string::npos) << t.out;
    const std::string line = t.out.substr(at, t.out.find('\n', at) - at);
    EXPECT_NE(line.find(" floor "), std::string::npos) << line;
    EXPECT_NE(line.find(" cylinder "), std::string::npos) << line;
    EXPECT_EQ(line.find(" left "), std::string::npos) << line;
    EXPECT_EQ(line.find(" right "), std::string::npos) << line;
    // A bad bin is one line naming it, exit 2.
    const Result bad = run("analyze " + d.string() + " --radial-bin 0x");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--radial-bin"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("0x"), std::string::npos) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
    const Result zero = run("analyze " + d.string() + " --radial-bin 0");
    EXPECT_EQ(zero.status, 2);
    EXPECT_NE(zero.err.find("--radial-bin must be > 0, got 0"), std::string::npos) << zero.err;
}

TEST(CylinderCommands, SummaryCountsInteriorSpheresAsAnalyze) {
    // The interior needs the surface of the cylinder's columns, not of its
    // bounding box's empty corners.
    const fs::path d = scratch("summary");
    const nlohmann::json j = poured(d, 6.0, 24.0, 5);
    const nlohmann::json s = json_of(d / "summary.json");
    EXPECT_GT(s["coordination_interior"]["count"].get<int>(), 0);
    EXPECT_EQ(s["coordination_interior"]["count"], j["interior_n"]);
    EXPECT_NEAR(s["mean_coordination_interior"].get<double>(), j["coordination"]["mean"].get<double>(), 1e-12);
}

TEST(CylinderCommands, PlotDrawsTheRadialProfileAndReadsTheCylinderWalls) {
    const fs::path d = scratch("plot");
    poured(d, 6.0, 20.0, 2);
    for (const char* what : {"radial", "profile", "coordination"}) {
        const fs::path out = d / (std::string(what) + ".png");
        const Result r = run("plot " + d.string() + " --what " + what + " --out " + out.string());
        EXPECT_EQ(r.status, 0) << what << ": " << r.err;
        EXPECT_GT(fs::file_size(out), 1000u) << what;
    }
    // A box has no radial profile: one line, exit 2.
    const fs::path box = scratch("plot-box");
    ASSERT_EQ(run("generate --dim 3 --width 8 --radius 1 --height 10 --quiet --out " + box.string()).status, 0);
    ASSERT_EQ(run("analyze " + box.string()).status, 0);
    EXPECT_FALSE(fs::exists(box / "radial_profile.csv"));
    const Result r = run("plot " + box.string() + " --what radial --out " + (box / "r.png").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("radial"), std::string::npos) << r.err;
}

TEST(CylinderCommands, RenderDrawsTheCylinderNotItsBoundingBox) {
    const fs::path d = scratch("render");
    poured(d, 5.0, 16.0, 1);
    // A horizontal slice: the wall is one circle named cylinder, of the
    // cylinder's radius in pixels (plus half the band), about its axis.
    const Result s = run("render " + d.string() + " --slice z=5 --out " + (d / "z.svg").string());
    ASSERT_EQ(s.status, 0) << s.err;
    const std::string svg = slurp(d / "z.svg");
    EXPECT_NE(svg.find("<circle class=\"wall\" id=\"cylinder\""), std::string::npos);
    for (const char* name : {"\"left\"", "\"right\"", "\"floor\"", "\"lid\""}) EXPECT_EQ(svg.find(name), std::string::npos) << name;
    // A vertical slice at x = Rc + 3: side walls at the chord's ends, y = Rc -+ 4.
    const Result v = run("render " + d.string() + " --slice x=8 --out " + (d / "x.svg").string());
    ASSERT_EQ(v.status, 0) << v.err;
    const std::string xs = slurp(d / "x.svg");
    for (const char* name : {"\"cylinder\"", "\"floor\"", "\"lid\""}) EXPECT_NE(xs.find(name), std::string::npos) << name;
    for (const char* name : {"\"left\"", "\"right\""}) EXPECT_EQ(xs.find(name), std::string::npos) << name;
    // x = 2 Rc only touches the cylinder: floor and lid, no side wall.
    const Result m = run("render " + d.string() + " --slice x=10 --out " + (d / "x10.svg").string());
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(slurp(d / "x10.svg").find("\"cylinder\""), std::string::npos);
    // The perspective picture.
    const Result p = run("render " + d.string() + " --contacts --out " + (d / "p.png").string());
    ASSERT_EQ(p.status, 0) << p.err;
    EXPECT_GT(fs::file_size(d / "p.png"), 1000u);
}

TEST(CylinderCommands, VoronoiReportsItsApproximateTiling) {
    const fs::path d = scratch("voronoi");
    const double rc = 5.0, h = 20.0;
    ASSERT_EQ(run("generate --dim 3 --container cylinder --cyl-radius 5 --radius 1 --height 20 --seed 4 --quiet --out " +
                  d.string())
                  .status,
              0);
    const Result r = run("voronoi " + d.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("approximate"), std::string::npos) << r.out;
    const nlohmann::json j = json_of(d / "voronoi.json");
    EXPECT_EQ(j["container"], "cylinder");
    const auto& t = j["tiling"];
    EXPECT_TRUE(t["approximate"].get<bool>());
    const double cyl = kPi * rc * rc * h;
    EXPECT_DOUBLE_EQ(t["box_measure"].get<double>(), cyl);
    // The cells cover the cylinder (each is cut by a tangent plane, a
    // half-space holding the whole cylinder), a little more than it.
    const double sum = t["measure_sum"].get<double>();
    EXPECT_GE(sum, cyl * (1 - 1e-9));
    EXPECT_LT(sum, 4.0 * rc * rc * h);
    EXPECT_NEAR(t["relative_error"].get<double>(), (sum - cyl) / cyl, 1e-12);
    // A few per cent: each wall cell overshoots between its tangent plane and the wall.
    EXPECT_GT(t["relative_error"].get<double>(), 0.001);
    EXPECT_LT(t["relative_error"].get<double>(), 0.03);
    // The cylinder's faces name it (its neighbour id, the wall node n+2).
    const std::string cells = slurp(d / "cells.csv");
    EXPECT_NE(cells.find(",cylinder,"), std::string::npos);
    EXPECT_NE(cells.find(",floor,"), std::string::npos);
    EXPECT_EQ(cells.find(",left,"), std::string::npos);
    // validate checks the files: cells convex, holding their centres, the sum in range.
    const Result v = run("validate " + d.string());
    EXPECT_EQ(v.status, 0) << v.out << v.err;
}

TEST(CylinderCommands, ExportsRecordTheCylinder) {
    const fs::path d = scratch("export");
    ASSERT_EQ(run("generate --dim 3 --container cylinder --cyl-radius 4 --radius 1 --height 10 --seed 1 --quiet --out " +
                  d.string())
                  .status,
              0);
    for (const char* to : {"lammps", "xyz", "vtp", "mat"}) {
        const Result r = run("export " + d.string() + " --to " + to);
        ASSERT_EQ(r.status, 0) << to << ": " << r.err;
    }
    const std::string lammps = slurp(d / "packing.data");
    EXPECT_NE(lammps.substr(0, lammps.find('\n')).find("cylinder of radius 4 about the vertical axis x = y = 4"),
              std::string::npos);
    EXPECT_NE(lammps.find("0 8 xlo xhi\n0 8 ylo yhi\n0 10 zlo zhi\n"), std::string::npos) << lammps.substr(0, 400);
    const std::string xyz = slurp(d / "packing.xyz");
    EXPECT_NE(xyz.find("dimension=3 container=cylinder cyl_radius=4\n"), std::string::npos);
    const std::string vtp = slurp(d / "packing.vtp");
    EXPECT_NE(vtp.find("2 cylinder"), std::string::npos);
    EXPECT_NE(vtp.find("container: cylinder of radius 4"), std::string::npos);
    // MATLAB: params.container = 'cylinder', params.cyl_radius = 4, the
    // curved wall (node n+2) named cylinder in walls.
    mat_t* mat = Mat_Open((d / "packing.mat").string().c_str(), MAT_ACC_RDONLY);
    ASSERT_NE(mat, nullptr);
    matvar_t* params = Mat_VarRead(mat, "params");
    matvar_t* walls = Mat_VarRead(mat, "walls");
    ASSERT_NE(params, nullptr);
    ASSERT_NE(walls, nullptr);
    const auto text = [](matvar_t* v) { return std::string(static_cast<const char*>(v->data), v->dims[1]); };
    matvar_t* container = Mat_VarGetStructFieldByName(params, "container", 0);
    matvar_t* radius = Mat_VarGetStructFieldByName(params, "cyl_radius", 0);
    ASSERT_NE(container, nullptr);
    ASSERT_NE(radius, nullptr);
    EXPECT_EQ(text(container), "cylinder");
    EXPECT_EQ(*static_cast<const double*>(radius->data), 4.0);
    EXPECT_EQ(text(Mat_VarGetCell(walls, 1)), "cylinder");
    EXPECT_EQ(text(Mat_VarGetCell(walls, 0)), "floor");
    Mat_VarFree(params);
    Mat_VarFree(walls);
    Mat_Close(mat);
}

TEST(CylinderCommands, PercolateSpansFloorToLidOnly) {
    const fs::path d = scratch("percolate");
    ASSERT_EQ(run("generate --dim 3 --container cylinder --cyl-radius 4 --radius 1 --height 12 --seed 2 --quiet --out " +
                  d.string())
                  .status,
              0);
    // The poured top rarely touches the lid: the top zone is the lid's end.
    const Result r =
        run("percolate " + d.string() + " --runs 5 --direction all --top-zone 1 --out " + (d / "perc").string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = json_of(d / "perc" / "percolation.json");
    EXPECT_EQ(j["directions"], nlohmann::json::array({"vertical"}));
    EXPECT_EQ(j["spanning"]["vertical"], "floor to lid");
    EXPECT_TRUE(j["thresholds"]["vertical"]["defined"].get<bool>());
    for (const char* dir : {"horizontal", "depth", "both"}) {
        const Result bad = run("percolate " + d.string() + " --runs 5 --direction " + dir + " --out " + (d / "bad").string());
        EXPECT_EQ(bad.status, 2) << dir;
        EXPECT_NE(bad.err.find("cylinder"), std::string::npos) << bad.err;
        EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
    }
}
