// contacts.mtx (io::read_contacts_mtx), with the dimension hint 2 and 3. An
// accepted file must give a well-formed graph (row > col, in range, no
// wall-wall pair, sorted, unique) that writes back and reads back the same.
#include "fuzz_support.hpp"
#include "graph_checks.hpp"
#include "pourpack/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("contacts.mtx");
    static const std::string out = fuzz::scratch("contacts-again.mtx");
    fuzz::write_file(in, data, size);
    for (const int hint : {2, 3}) {
        ContactGraph g;
        if (!fuzz::accepts(in, [&] { g = io::read_contacts_mtx(in, hint); })) continue;
        fuzz::check_graph(g);
        io::write_contacts_mtx(out, g);
        // The file written names its walls: any hint reads it back the same.
        FUZZ_CHECK(fuzz::same_graph(io::read_contacts_mtx(out, 5 - g.dimension()), g));
    }
    return 0;
}
