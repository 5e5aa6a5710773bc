// particles.csv (io::read_particles_csv). An accepted file must hold finite
// values and positive radii (discs or spheres), and write back and read back
// bit for bit (particles_checks.hpp).
#include "fuzz_support.hpp"
#include "particles_checks.hpp"
#include "pourpack/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("particles.csv");
    static const std::string out = fuzz::scratch("particles-again.csv");
    fuzz::write_file(in, data, size);
    Packing p;
    if (!fuzz::accepts(in, [&] { io::read_particles_csv(in, p); })) return 0;
    fuzz::check_particles(
        p, out, [](const std::string& path, Packing& q) { io::read_particles_csv(path, q); },
        [](const std::string& path, const Packing& q) { io::write_particles_csv(path, q); });
    return 0;
}
