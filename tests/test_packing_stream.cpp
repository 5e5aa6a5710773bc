// Issue 15, contacts during deposition and files while it runs:
// - ContactFinder (particles arriving in placement order) gives
//   ContactGraph::build's graph exactly, in 2D and 3D, walled and periodic,
//   with a lid, a neck, several radii, boxes just over the limits;
// - PackingStream's files (a second thread) are write_packing_folder's byte
//   for byte, also when its guess of the counts has the wrong number of
//   digits (the Matrix Market header then moves the body);
// - a stream dropped before finish() leaves no file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "contacts/contact_finder.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/packing_stream.hpp"
#include "pourpack/packing_writer.hpp"
#include "test_support.hpp"

using namespace pourpack;
using pourpack::testing::slurp;
using pourpack::testing::TempDir;

namespace {

struct Case {
    const char* name;
    int dim;
    double width, depth, height;  // height: +inf for an open top
    bool periodic;
    double rmin, rmax, neck, eps;
    std::uint64_t count;
    Method method = Method::Exact;
};

DepositionOptions options_of(const Case& c, std::uint64_t seed) {
    DepositionOptions o;
    o.box = pourpack::Container{c.width, c.height, c.depth, c.dim, c.periodic};
    o.radii = c.rmin == c.rmax ? RadiusDistribution::mono(c.rmax) : RadiusDistribution::uniform(c.rmin, c.rmax);
    o.neck = c.neck;
    o.count = c.count;
    o.seed = seed;
    o.method = c.method;
    o.max_failures = 200;
    return o;
}

const double kOpen = std::numeric_limits<double>::infinity();

const std::vector<Case>& cases() {
    static const std::vector<Case> all = {
        {"discs-walls", 2, 60, 0, kOpen, false, 1, 1, 0, 1e-6, 1500},
        {"discs-lid-poly", 2, 50, 0, 40, false, 0.5, 2, 0, 1e-3, 0},
        {"discs-periodic", 2, 41, 0, kOpen, true, 1, 2.5, 0, 1e-6, 1200},
        {"discs-periodic-narrow", 2, 8.01, 0, kOpen, true, 1, 2, 0, 1e-6, 300},
        {"discs-narrow", 2, 2.0000001, 0, kOpen, false, 1, 1, 0, 1e-6, 50},
        {"discs-neck", 2, 40, 0, kOpen, false, 1, 1, 0.3, 1e-6, 800},
        {"discs-step", 2, 30, 0, 30, false, 1, 1.5, 0, 1e-2, 0, Method::Step},
        {"discs-rsa", 2, 30, 0, 30, false, 1, 1, 0, 1e-2, 200, Method::Rsa},
        {"spheres-walls", 3, 12, 10, kOpen, false, 1, 1, 0, 1e-6, 900},
        {"spheres-lid-poly", 3, 10, 10, 8, false, 0.6, 1, 0, 1e-3, 0},
        {"spheres-periodic", 3, 11, 9, kOpen, true, 0.8, 1, 0, 1e-6, 700},
        {"spheres-periodic-narrow", 3, 4.01, 4.01, kOpen, true, 1, 1, 0, 1e-6, 120},
        {"spheres-neck", 3, 9, 9, kOpen, false, 1, 1, 0.25, 1e-6, 500},
        {"spheres-narrow", 3, 2.0000001, 2.0000001, kOpen, false, 1, 1, 0, 1e-6, 30},
    };
    return all;
}

ContactGraph found_during(const Packing& p, const Case& c, std::size_t block) {
    detail::ContactFinder finder(p.box, c.eps, c.neck, p.max_radius(), c.count);
    for (std::size_t i = 0; i < p.size(); i += block) {
        const std::size_t k = std::min(block, p.size() - i);
        finder.add(k, p.x.data() + i, p.y.data() + i, c.dim == 3 ? p.z.data() + i : nullptr, p.r.data() + i);
    }
    return finder.finish();
}

}  // namespace

TEST(ContactFinder, SameGraphAsTheContactPass) {
    for (const Case& c : cases()) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            Deposition d(options_of(c, seed));
            d.compute();
            const Packing& p = d.packing();
            ASSERT_GT(p.size(), 10u) << c.name;
            const ContactGraph expected = ContactGraph::build(p, c.eps, c.neck);
            // Blocks of one particle and of many: the same graph.
            for (const std::size_t block : {std::size_t{1}, std::size_t{97}}) {
                const ContactGraph got = found_during(p, c, block);
                EXPECT_EQ(got.discs(), expected.discs()) << c.name << " seed " << seed;
                EXPECT_EQ(got.edges(), expected.edges()) << c.name << " seed " << seed << " block " << block;
            }
            if (c.method != Method::Rsa) {
                EXPECT_GT(expected.edges().size(), p.size()) << c.name;  // a graph worth comparing
            }
        }
    }
}

TEST(ContactFinder, HandCountedContactsAndWalls) {
    // Three unit discs on the floor of a box 6 wide, touching in a row, and
    // one resting in the groove of the first two; the first touches the
    // left wall, the third the right one. Edges (0-based nodes, the walls
    // n + 0..3 = floor, left, right, lid): (1,0), (2,1), (3,0), (3,1);
    // floor 0, 1, 2; left 0; right 2.
    Packing p;
    p.box = {6.0, kOpen};
    p.push_back(1.0, 1.0, 1.0);
    p.push_back(3.0, 1.0, 1.0);
    p.push_back(5.0, 1.0, 1.0);
    p.push_back(2.0, 1.0 + std::sqrt(3.0), 1.0);
    detail::ContactFinder finder(p.box, 1e-9, 0.0, 1.0, 0);
    finder.add(p.size(), p.x.data(), p.y.data(), nullptr, p.r.data());
    const ContactGraph g = finder.finish();
    const std::vector<Edge> expected = {{1, 0}, {2, 1}, {3, 0}, {3, 1}, {4, 0}, {4, 1}, {4, 2}, {5, 0}, {6, 2}};
    EXPECT_EQ(g.edges(), expected);
}

namespace {

// The folder write_packing_folder makes of a finished packing, and the one a
// PackingStream makes while the same deposition runs (expected: the guess).
void both_folders(const Case& c, std::uint64_t seed, const std::vector<std::string>& formats, std::uint64_t expected,
                  const std::filesystem::path& whole, const std::filesystem::path& streamed) {
    DepositionOptions o = options_of(c, seed);
    {
        Deposition d(o);
        d.compute();
        const ContactGraph g = ContactGraph::build(d.packing(), c.eps, c.neck);
        OutputFolder folder(whole.string());
        PackingFiles files;
        files.formats = formats;
        write_packing_folder(folder, d.packing(), g, "{}", files);
        folder.keep();
    }
    // As `pourpack generate` runs: the deposition keeps no particles, the
    // stream's copy is the packing.
    OutputFolder folder(streamed.string());
    PackingStream stream(folder, formats, o.box, c.eps, c.neck, o.radii.rmax(), expected);
    o.on_placed = [&](const PlacedBlock& b) { stream.add(b); };
    o.keep_particles = false;
    Deposition d(o);
    d.compute();
    EXPECT_EQ(d.packing().size(), 0u) << c.name;
    stream.finish();
    const Packing p = stream.take_particles(d.packing().box);
    const std::vector<std::uint32_t> f(stream.coordination().begin(), stream.coordination().end());
    const WallCounts walls = stream.wall_counts();
    const std::size_t contacts = stream.contact_count();
    const ContactGraph g = stream.graph();  // after take_particles: the finder keeps the count
    EXPECT_EQ(f, g.coordination()) << c.name;
    EXPECT_EQ(walls, g.wall_contacts()) << c.name;
    EXPECT_EQ(contacts, g.edges().size()) << c.name;
    EXPECT_EQ(g.edges(), ContactGraph::build(p, c.eps, c.neck).edges()) << c.name;
    PackingFiles files;
    files.formats = formats;
    files.streamed = &stream;
    write_packing_folder(folder, p, g, "{}", files);
    folder.keep();
}

}  // namespace

TEST(PackingStream, FilesAreTheWholePackingWritersBytes) {
    TempDir tmp("packing_stream");
    const std::vector<std::string> formats = {"csv", "npy"};
    int compared = 0;
    int index = 0;
    for (const Case& c : cases()) {
        // The count as the guess of the headers; for a disc and a sphere
        // case also guesses with too few and too many digits.
        std::vector<std::uint64_t> guesses{c.count};
        if (index == 0 || index == 8) guesses.insert(guesses.end(), {3, 123456789});
        ++index;
        for (const std::uint64_t guess : guesses) {
            const auto whole = tmp.path() / (std::string(c.name) + "-whole-" + std::to_string(guess));
            const auto streamed = tmp.path() / (std::string(c.name) + "-streamed-" + std::to_string(guess));
            both_folders(c, 7, formats, guess, whole, streamed);
            for (const char* name : {"particles.csv", "contacts.mtx", "particles.npy", "contacts.npy", "summary.json"}) {
                EXPECT_EQ(slurp(whole / name), slurp(streamed / name)) << c.name << " guess " << guess << " " << name;
                ++compared;
            }
        }
    }
    EXPECT_EQ(compared, (static_cast<int>(cases().size()) + 4) * 5);
}

TEST(PackingStream, ManyBlocksWhileTheDepositionRuns) {
    // 40000 discs: blocks of DepositionOptions' hand-over (16384) arrive
    // while the deposition runs, the writer a second thread.
    TempDir tmp("packing_stream");
    const Case c{"discs-many", 2, 400, 0, kOpen, false, 1, 1.5, 0, 1e-6, 40000};
    both_folders(c, 3, {"csv"}, 40000, tmp.path() / "whole", tmp.path() / "streamed");
    EXPECT_EQ(slurp(tmp.path() / "whole" / "contacts.mtx"), slurp(tmp.path() / "streamed" / "contacts.mtx"));
    EXPECT_EQ(slurp(tmp.path() / "whole" / "particles.csv"), slurp(tmp.path() / "streamed" / "particles.csv"));
    EXPECT_GT(slurp(tmp.path() / "whole" / "particles.csv").size(), 40000u * 30);
}

TEST(PackingStream, DroppedBeforeFinishLeavesNoFile) {
    TempDir tmp("packing_stream");
    const Case& c = cases().front();
    DepositionOptions o = options_of(c, 1);
    {
        OutputFolder folder(tmp.file("out"));
        PackingStream stream(folder, std::vector<std::string>{"csv", "npy"}, o.box, c.eps, c.neck, o.radii.rmax(),
                             c.count);
        o.on_placed = [&](const PlacedBlock& b) { stream.add(b); };
        Deposition d(o);
        d.compute();
        // No finish(), no keep(): as when a later step of the command fails.
    }
    EXPECT_TRUE(!std::filesystem::exists(tmp.path() / "out") || std::filesystem::is_empty(tmp.path() / "out"));
}

TEST(PackingStream, KeepingNoParticlesNeedsAConsumer) {
    DepositionOptions o = options_of(cases().front(), 1);
    o.keep_particles = false;
    EXPECT_THROW(Deposition{o}, std::invalid_argument);
}
