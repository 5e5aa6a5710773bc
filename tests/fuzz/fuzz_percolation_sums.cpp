// The sums another MPI process sends to `percolate --mpi` (newman_ziff.cpp,
// PercolationJob::all_gather): two processes, the second one's bytes from the
// fuzzer: a 4-byte little-endian length L, then L bytes for the first round
// (the curves' sums) and the rest for the second (the cluster statistics). Whatever they hold, compute() either succeeds with sane figures
// (thresholds in [0, 1], curves finite) or throws std::runtime_error
// "percolation: ...": never a crash, an out-of-bounds read or a hang.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "pourpack/percolation.hpp"
#include "pourpack/wall.hpp"

namespace {

using namespace pourpack;

// A 6 x 6 square lattice with its bottom row on the floor and its top row on the lid.
ContactGraph lattice() {
    constexpr std::uint32_t L = 6, n = L * L;
    const auto floor = static_cast<std::uint32_t>(n + wall_offset(Wall::Floor, 2));
    const auto lid = static_cast<std::uint32_t>(n + wall_offset(Wall::Lid, 2));
    std::vector<Edge> e;
    for (std::uint32_t j = 0; j < L; ++j)
        for (std::uint32_t i = 0; i < L; ++i) {
            const std::uint32_t id = j * L + i;
            if (i + 1 < L) e.push_back({id + 1, id});
            if (j + 1 < L) e.push_back({id + L, id});
            if (j == 0) e.push_back({floor, id});
            if (j == L - 1) e.push_back({lid, id});
        }
    return ContactGraph(n, std::move(e));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ContactGraph graph = lattice();
    static std::vector<double> x, y;
    if (x.empty())
        for (int k = 0; k < 36; ++k) {
            x.push_back(k % 6);
            y.push_back(k / 6);
        }
    if (size < 4) return 0;
    const std::size_t first = std::min<std::size_t>(
        size - 4, std::size_t{data[0]} | std::size_t{data[1]} << 8 | std::size_t{data[2]} << 16 | std::size_t{data[3]} << 24);
    const std::string bytes(reinterpret_cast<const char*>(data) + 4, size - 4);
    const std::string rounds[2] = {bytes.substr(0, first), bytes.substr(first)};
    int round = 0;
    PercolationOptions o;
    o.runs = 4;
    Percolation perc(o);
    PercolationJob job;
    job.first = 0;
    job.last = 2;
    job.all_gather = [&](const std::string& mine) {
        FUZZ_CHECK(round < 2);
        return std::vector<std::string>{mine, rounds[round++]};
    };
    try {
        perc.compute(graph, NetworkGeometry::plane(x, y), job);
    } catch (const std::runtime_error& e) {
        FUZZ_CHECK(std::string(e.what()).rfind("percolation: ", 0) == 0);
        return 0;
    }
    const ThresholdEstimate& t = perc.threshold();
    FUZZ_CHECK(!t.defined || (t.min >= 0.0 && t.max <= 1.0));
    for (double v : perc.curve().spanning[0]) FUZZ_CHECK(std::isfinite(v));
    return 0;
}
