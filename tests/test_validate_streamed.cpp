// validate_streamed (validate_streamed.hpp) against validate() on the loaded
// folder: the same report, check for check, count for count, example for
// example, on generated folders (2D and 3D, csv and npy, walls and periodic,
// lid and open top, mono- and polydisperse) long enough that the window
// forgets most particles, and on corrupted copies of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"
#include "pourpack/validate.hpp"
#include "pourpack/validate_streamed.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace pourpack;

namespace {

/// The suite's folder NAME (not emptied: the cases are generated once).
fs::path scratch(const std::string& name) {
    static const fs::path base = pourpack::testing::scratch("validate_streamed", "_base").parent_path();
    return base / name;
}
/// Removes the suite's folders at the end.
struct Cleanup : ::testing::Environment {
    void TearDown() override { fs::remove_all(scratch("_base").parent_path()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);
pourpack::testing::CliResult run(const std::string& args) { return pourpack::testing::run_cli("validate_streamed", args); }

std::string text_of(const ValidationReport& report) {
    std::string s;
    for (const auto& c : report.checks) {
        s += c.name + ": " + std::to_string(c.failures) + (c.not_checked.empty() ? "" : " [" + c.not_checked + "]") +
             (c.not_applicable ? " n/a" : "") + "\n";
        for (const auto& e : c.examples) s += "    " + e + "\n";
    }
    return s;
}

ValidationReport in_memory(const fs::path& dir) {
    const LoadedFolder f = load_folder(dir.string());
    ValidationOptions o;
    o.eps = f.eps;
    o.neck = f.neck;
    const SummaryChecks sc = summary_checks(f.summary.json);
    sc.apply(o);
    return validate(f.packing, f.graph, o);
}

/// Both reports of `dir`, expected equal; returns the streamed one.
StreamedValidation expect_same(const fs::path& dir, StreamedValidationOptions so = {}) {
    SCOPED_TRACE(dir.string());
    const ValidationReport a = in_memory(dir);
    StreamedValidation b = validate_streamed(dir.string(), so);
    EXPECT_EQ(text_of(a), text_of(b.report));
    const LoadedFolder f = load_folder(dir.string());
    EXPECT_EQ(b.particles, f.packing.size());
    EXPECT_EQ(b.contacts, f.graph.edges().size());
    EXPECT_EQ(b.dimension, f.packing.dimension());
    return b;
}

fs::path generated(const std::string& name, const std::string& args) {
    const fs::path dir = scratch(name);
    if (!fs::exists(dir / "summary.json")) {
        const auto g = run("generate " + args + " --quiet --out " + dir.string());
        EXPECT_EQ(g.status, 0) << g.err;
    }
    return dir;
}

/// A copy of `dir` with the packing and matrix replaced (same formats).
fs::path corrupted(const fs::path& dir, const std::string& name, const std::function<void(Packing&, std::vector<Edge>&)>& change) {
    LoadedFolder f = load_folder(dir.string());
    std::vector<Edge> edges = f.graph.edges();
    change(f.packing, edges);
    const fs::path out = scratch(name);
    fs::remove_all(out);
    fs::create_directories(out);
    fs::copy_file(dir / "summary.json", out / "summary.json");
    const ContactGraph g(f.packing.size(), std::move(edges), f.packing.dimension());
    if (f.format == "npy") {
        io::write_particles_npy((out / "particles.npy").string(), f.packing);
        io::write_contacts_npy((out / "contacts.npy").string(), g);
    } else {
        io::write_particles_csv((out / "particles.csv").string(), f.packing);
        io::write_contacts_mtx((out / "contacts.mtx").string(), g);
    }
    return out;
}

struct Case {
    const char* name;
    const char* args;
};
const Case kCases[] = {
    {"2d-mono-csv-open", "--width 40 --radius 1 --count 100000 --seed 3 --no-dense"},
    {"2d-poly-npy-lid", "--width 40 --height 5000 --radius 0.5:1 --seed 5 --format npy --no-dense"},
    {"2d-mix-csv-periodic", "--width 30 --mixture 0.5:0.7,1:0.3 --count 60000 --seed 8 --periodic --no-dense"},
    {"2d-normal-npy-open", "--width 40 --normal 1:0.1 --radius 0.7:1.3 --count 60000 --seed 9 --format npy --no-dense"},
    {"3d-mono-npy-open", "--dim 3 --width 8 --depth 8 --radius 1 --count 50000 --seed 2 --format npy --no-dense"},
    {"3d-poly-csv-periodic-lid", "--dim 3 --width 8 --depth 8 --height 2600 --radius 0.7:1 --seed 4 --periodic --no-dense"},
};

const fs::path& folder(int k) {
    static std::vector<fs::path> dirs(std::size(kCases));
    if (dirs[static_cast<std::size_t>(k)].empty()) dirs[static_cast<std::size_t>(k)] = generated(kCases[k].name, kCases[k].args);
    return dirs[static_cast<std::size_t>(k)];
}

}  // namespace

TEST(ValidateStreamed, SameReportOnGeneratedFolders) {
    for (int k = 0; k < static_cast<int>(std::size(kCases)); ++k) {
        SCOPED_TRACE(kCases[k].name);
        StreamedValidationOptions so;
        so.block = 2048;  // the window holds the block being read: small blocks, small windows
        const StreamedValidation v = expect_same(folder(k), so);
        EXPECT_TRUE(v.report.ok()) << text_of(v.report);
        EXPECT_GT(v.particles, 30000u);
        // The window forgot most particles.
        EXPECT_LT(v.peak_window, v.particles / 2) << v.peak_window << " of " << v.particles;
    }
}

TEST(ValidateStreamed, KolmogorovSmirnovInSlicesIsExact) {
    // A sample larger than ks_memory is sorted a slice at a time: the same
    // statistic (a failing one is printed, so compare with a tiny memory and
    // with the whole: the reports are equal in both).
    StreamedValidationOptions so;
    so.ks_memory = 1000;
    so.block = 1000;
    expect_same(folder(3), so);
    // Without the attempts in the summary: the placed radii, re-read.
    const fs::path dir = scratch("2d-normal-no-attempts");
    fs::remove_all(dir);
    fs::copy(folder(3), dir);
    nlohmann::json s = nlohmann::json::parse(pourpack::testing::slurp(dir / "summary.json"));
    s.erase("attempts");
    pourpack::testing::spit(dir / "summary.json", s.dump(2));
    expect_same(dir, so);
    // A distribution that the sample fails: the same D from the slices.
    nlohmann::json t = s;
    t["parameters"]["distribution"] = nlohmann::json::parse(R"({"kind": "uniform", "rmin": 0.7, "rmax": 1.3})");
    pourpack::testing::spit(dir / "summary.json", t.dump(2));
    const StreamedValidation v = expect_same(dir, so);
    EXPECT_FALSE(v.report.ok()) << text_of(v.report);
}

TEST(ValidateStreamed, CorruptedCopiesFailTheSameWay) {
    for (const int k : {0, 1, 4}) {
        const fs::path& dir = folder(k);
        const std::string base = kCases[k].name;
        // A particle moved onto an earlier one: overlap (and the matrix).
        expect_same(corrupted(dir, base + "-overlap", [](Packing& p, std::vector<Edge>&) {
            const std::size_t i = p.size() / 2;
            p.x[i] = p.x[i - 3] + 0.1;
            p.y[i] = p.y[i - 3];
            if (p.dimension() == 3) p.z[i] = p.z[i - 3];
        }));
        // A contact row deleted, a bogus contact against a long-forgotten
        // particle and a bogus wall contact added: matrix.
        expect_same(corrupted(dir, base + "-matrix", [](Packing& p, std::vector<Edge>& e) {
            const auto row = static_cast<std::uint32_t>(p.size() * 2 / 3);
            std::erase_if(e, [&](const Edge& x) { return x.row == row; });
            e.push_back(Edge{static_cast<std::uint32_t>(p.size() - 10), 5});
            e.push_back(Edge{static_cast<std::uint32_t>(p.size() - 7), static_cast<std::uint32_t>(p.size() - 9000)});
            e.push_back(Edge{static_cast<std::uint32_t>(p.size() + 1), static_cast<std::uint32_t>(p.size() / 3)});
            std::sort(e.begin(), e.end(), [](const Edge& a, const Edge& b) {
                return a.row != b.row ? a.row < b.row : a.col < b.col;
            });
        }));
        // A particle lifted off its supports: stable (and the matrix).
        expect_same(corrupted(dir, base + "-floating", [](Packing& p, std::vector<Edge>&) {
            const std::size_t i = p.size() / 2;
            (p.dimension() == 3 ? p.z : p.y)[i] += 0.3;
        }));
        // A radius changed: radii (and perhaps overlap and the matrix).
        expect_same(corrupted(dir, base + "-radius", [](Packing& p, std::vector<Edge>&) {
            // (within the summary's rmin..rmax, which the loader checks)
            p.r[p.size() / 4] *= 1.0 - 5e-13;
            p.r[p.size() / 2] *= 1.0 - 4e-13;
        }));
    }
    // Each corruption fails its check.
    const auto fails = [](const std::string& name, const std::string& check) {
        const StreamedValidation v = validate_streamed(scratch(name).string());
        bool found = false;
        for (const auto& c : v.report.checks)
            if (c.name == check) found = c.failures > 0;
        EXPECT_TRUE(found) << name << "\n" << text_of(v.report);
    };
    fails("2d-mono-csv-open-overlap", "overlap");
    fails("2d-mono-csv-open-matrix", "matrix");
    fails("2d-mono-csv-open-floating", "stable");
    fails("2d-mono-csv-open-radius", "radii");
    fails("3d-mono-npy-open-floating", "stable");
}

TEST(ValidateStreamed, MalformedFilesGiveTheLoadersMessage) {
    const fs::path& src = folder(0);
    const std::string csv = pourpack::testing::slurp(src / "particles.csv");
    const std::string mtx = pourpack::testing::slurp(src / "contacts.mtx");
    const auto message = [](const std::function<void()>& f) -> std::string {
        try {
            f();
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    const auto expect_same_error = [&](const std::string& name, const std::string& particles, const std::string& contacts) {
        const fs::path dir = scratch(name);
        fs::remove_all(dir);
        fs::create_directories(dir);
        fs::copy_file(src / "summary.json", dir / "summary.json");
        pourpack::testing::spit(dir / "particles.csv", particles);
        pourpack::testing::spit(dir / "contacts.mtx", contacts);
        const std::string a = message([&] { (void)load_folder(dir.string()); });
        const std::string b = message([&] { (void)validate_streamed(dir.string()); });
        EXPECT_NE(a, "(no error)") << name;
        EXPECT_EQ(a, b) << name;
    };
    const std::size_t mid = csv.find('\n', csv.size() / 2) + 1;
    expect_same_error("bad-number", csv.substr(0, mid) + "99999,1,x,1\n" + csv.substr(mid), mtx);
    expect_same_error("truncated-csv", csv.substr(0, mid), mtx);
    const std::size_t line3 = mtx.find('\n', mtx.find('\n', mtx.find('\n') + 1) + 1) + 1;
    expect_same_error("bad-mtx", csv, mtx.substr(0, line3) + "3 3\n" + mtx.substr(line3));
    expect_same_error("short-mtx", csv, mtx.substr(0, mtx.size() / 2 + 1 + mtx.substr(mtx.size() / 2).find('\n')));

    // Unsorted entries: the loader sorts them, streaming refuses.
    const fs::path dir = scratch("unsorted");
    fs::remove_all(dir);
    fs::copy(src, dir);
    const std::size_t last = mtx.rfind('\n', mtx.size() - 2) + 1;
    pourpack::testing::spit(dir / "contacts.mtx", mtx.substr(0, line3) + mtx.substr(last) + mtx.substr(line3, last - line3));
    EXPECT_EQ(message([&] { (void)load_folder(dir.string()); }), "(no error)");
    EXPECT_NE(message([&] { (void)validate_streamed(dir.string()); }).find("contacts.mtx is not sorted by row"),
              std::string::npos);
}

TEST(ValidateStreamed, CommandLinePrintsTheSame) {
    for (const int k : {0, 4}) {
        const fs::path& dir = folder(k);
        const auto a = run("validate " + dir.string());
        const auto b = run("validate --stream " + dir.string());
        EXPECT_EQ(a.status, 0) << a.out << a.err;
        EXPECT_EQ(a.status, b.status);
        EXPECT_EQ(a.out, b.out);
        EXPECT_NE(a.out.find("valid"), std::string::npos) << a.out;
    }
    const fs::path bad = scratch("2d-mono-csv-open-matrix");
    if (fs::exists(bad)) {
        const auto a = run("validate " + bad.string());
        const auto b = run("validate --stream " + bad.string());
        EXPECT_EQ(a.status, 1);
        EXPECT_EQ(b.status, 1);
        EXPECT_EQ(a.out, b.out);
    }
    const auto c = run("validate --stream " + scratch("unsorted").string());
    if (fs::exists(scratch("unsorted"))) {
        EXPECT_EQ(c.status, 2) << c.out << c.err;
        EXPECT_NE(c.err.find("not sorted by row"), std::string::npos) << c.err;
    }
}
