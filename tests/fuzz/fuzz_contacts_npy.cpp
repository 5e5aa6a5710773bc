// contacts.npy (io::read_contacts_npy). The file does not hold the number of
// discs, so the input's first byte gives it and the dimension: discs = b / 2
// (0..127), dimension 2 + b % 2; the rest is the .npy file. An accepted file
// must give a well-formed graph that writes back and reads back the same.
#include "fuzz_support.hpp"
#include "graph_checks.hpp"
#include "pourpack/npy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    if (size < 1) return 0;
    static const std::string in = fuzz::scratch("contacts.npy");
    static const std::string out = fuzz::scratch("contacts-again.npy");
    const std::size_t discs = data[0] / 2;
    const int dimension = 2 + data[0] % 2;
    fuzz::write_file(in, data + 1, size - 1);
    ContactGraph g;
    if (!fuzz::accepts(in, [&] { g = io::read_contacts_npy(in, discs, dimension); })) return 0;
    FUZZ_CHECK(g.discs() == discs && g.dimension() == dimension);
    fuzz::check_graph(g);
    io::write_contacts_npy(out, g);
    FUZZ_CHECK(fuzz::same_graph(io::read_contacts_npy(out, discs, dimension), g));
    return 0;
}
