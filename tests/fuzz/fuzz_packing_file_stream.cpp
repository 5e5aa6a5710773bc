// The streamed readers of validate_streamed (src/io/packing_file_stream.hpp)
// against the whole-file readers: byte 0 picks the file, b % 4 = 0
// particles.csv, 1 particles.npy, 2 contacts.mtx (dimension hint 2 + b / 4 % 2),
// 3 contacts.npy (discs b / 8, dimension 2 + b / 4 % 2); the rest is the file.
// Both must accept it or both reject it with the same message; accepted, they
// must give the same particles, bit for bit, or the same edges once the
// streamed ones are sorted and their duplicates dropped.
#include <algorithm>
#include <vector>

#include "fuzz_support.hpp"
#include "io/packing_file_stream.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"

namespace {

/// The InputError text of `read`, or empty when it accepts.
template <class Read>
std::string outcome(const std::string& path, Read read) {
    std::string message;
    if (!fuzz::accepts(path, [&] {
            try {
                read();
            } catch (const pourpack::InputError& e) {
                message = e.what();
                throw;
            }
        }))
        FUZZ_CHECK(!message.empty());
    return message;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    if (size < 1) return 0;
    const int kind = data[0] % 4;
    const int dimension = 2 + data[0] / 4 % 2;
    const std::size_t discs = data[0] / 8;
    static const std::string names[4] = {fuzz::scratch("particles.csv"), fuzz::scratch("particles.npy"),
                                         fuzz::scratch("contacts.mtx"), fuzz::scratch("contacts.npy")};
    const std::string& in = names[kind];
    fuzz::write_file(in, data + 1, size - 1);
    if (kind < 2) {
        Packing whole;
        const std::string a = outcome(in, [&] {
            if (kind == 0)
                io::read_particles_csv(in, whole);
            else
                io::read_particles_npy(in, whole);
        });
        std::vector<double> x, y, z, r;
        int dim = 0;
        const std::string b = outcome(in, [&] {
            io::detail::ParticleFileReader reader(in);
            dim = reader.dimension();
            double c[3], rr = 0.0;
            while (reader.next(c, rr)) {
                x.push_back(c[0]);
                y.push_back(c[1]);
                if (dim == 3) z.push_back(c[2]);
                r.push_back(rr);
            }
        });
        if (a != b) fuzz::fail("the readers differ: '" + a + "' and '" + b + "'");
        if (!a.empty()) return 0;
        FUZZ_CHECK(dim == whole.dimension() && r.size() == whole.size());
        for (std::size_t i = 0; i < r.size(); ++i) {
            FUZZ_CHECK(fuzz::same(x[i], whole.x[i]) && fuzz::same(y[i], whole.y[i]) && fuzz::same(r[i], whole.r[i]));
            if (dim == 3) FUZZ_CHECK(fuzz::same(z[i], whole.z[i]));
        }
        return 0;
    }
    ContactGraph whole;
    const std::string a = outcome(in, [&] {
        whole = kind == 2 ? io::read_contacts_mtx(in, dimension) : io::read_contacts_npy(in, discs, dimension);
    });
    std::vector<Edge> edges;
    std::uint64_t stream_discs = 0;
    int stream_dim = 0;
    const std::string b = outcome(in, [&] {
        io::detail::ContactFileReader reader(in, discs, dimension);
        stream_discs = reader.discs();
        stream_dim = reader.dimension();
        Edge e{};
        while (reader.next(e)) edges.push_back(e);
    });
    if (a != b) fuzz::fail("the readers differ: '" + a + "' and '" + b + "'");
    if (!a.empty()) return 0;
    const auto less = [](const Edge& p, const Edge& q) { return p.row != q.row ? p.row < q.row : p.col < q.col; };
    std::sort(edges.begin(), edges.end(), less);
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    FUZZ_CHECK(stream_discs == whole.discs() && stream_dim == whole.dimension());
    FUZZ_CHECK(edges.size() == whole.edges().size());
    for (std::size_t k = 0; k < edges.size(); ++k)
        FUZZ_CHECK(edges[k].row == whole.edges()[k].row && edges[k].col == whole.edges()[k].col);
    return 0;
}
