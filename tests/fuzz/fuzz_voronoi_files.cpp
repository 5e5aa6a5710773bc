// voronoi.csv and cells.csv (check_voronoi_files, validate's reader of the
// Laguerre cells) against a fixed packing: byte 0 chooses it (even: 4 discs of
// R = 1 on a square lattice in a 4 x 4 box; odd: 8 spheres on a cubic lattice
// in a 4 x 4 x 4 box), the rest up to the first NUL byte is voronoi.csv, what
// follows it cells.csv (no NUL: no cells.csv). The checker never throws on a
// readable file: it counts what does not hold. Its report must be sound: at
// most 5 examples, each a non-empty single line, no more examples than
// failures, cells checked exactly when cells.csv is there, and the same report
// when it reads the same files again.
#include <algorithm>
#include <filesystem>

#include "fuzz_support.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/voronoi.hpp"

namespace {

using namespace pourpack;

struct Fixture {
    Packing packing;
    ContactGraph graph;
};

Fixture lattice(int dim) {
    Fixture f;
    f.packing.box.dimension = dim;
    f.packing.box.width = f.packing.box.height = 4.0;
    if (dim == 3) f.packing.box.depth = 4.0;
    for (int k = 0; k < (dim == 3 ? 2 : 1); ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                if (dim == 2) f.packing.push_back(1.0 + 2.0 * i, 1.0 + 2.0 * j, 1.0);
                else f.packing.push_back(1.0 + 2.0 * i, 1.0 + 2.0 * j, 1.0 + 2.0 * k, 1.0);
            }
    f.graph = ContactGraph::build(f.packing, 1e-9);
    return f;
}

bool same_report(const VoronoiCheck& a, const VoronoiCheck& b) {
    return a.failures == b.failures && a.examples == b.examples && a.cells_checked == b.cells_checked;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Fixture discs = lattice(2), spheres = lattice(3);
    static const std::string voronoi_csv = fuzz::scratch("voronoi.csv");
    static const std::string cells_csv = fuzz::scratch("cells.csv");
    if (size == 0) return 0;
    const Fixture& f = data[0] % 2 == 0 ? discs : spheres;
    const std::uint8_t* begin = data + 1;
    const std::uint8_t* end = data + size;
    const std::uint8_t* nul = std::find(begin, end, std::uint8_t{0});
    fuzz::write_file(voronoi_csv, begin, static_cast<std::size_t>(nul - begin));
    std::error_code ec;
    std::filesystem::remove(cells_csv, ec);
    const bool with_cells = nul != end;
    if (with_cells) fuzz::write_file(cells_csv, nul + 1, static_cast<std::size_t>(end - nul - 1));

    VoronoiCheck first, again;
    // A rejection names one of the two files: both are in the scratch folder.
    if (!fuzz::accepts(fuzz::scratch_dir().string(), [&] { first = check_voronoi_files(voronoi_csv, cells_csv, f.packing, f.graph); }))
        return 0;
    if (!with_cells) FUZZ_CHECK(!first.cells_checked);
    if (with_cells && first.failures == 0) FUZZ_CHECK(first.cells_checked);
    FUZZ_CHECK(first.examples.size() <= 5 && first.examples.size() <= first.failures);
    FUZZ_CHECK(first.failures == 0 || !first.examples.empty());
    for (const std::string& e : first.examples)
        FUZZ_CHECK(!e.empty() && e.find_first_of("\n\r") == std::string::npos);
    again = check_voronoi_files(voronoi_csv, cells_csv, f.packing, f.graph);
    FUZZ_CHECK(same_report(first, again));
    return 0;
}
