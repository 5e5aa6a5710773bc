// particles.npy (io::read_particles_npy). An accepted file must hold finite
// values and positive radii (discs or spheres), and write back and read back
// bit for bit (particles_checks.hpp).
#include "fuzz_support.hpp"
#include "particles_checks.hpp"
#include "pourpack/npy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("particles.npy");
    static const std::string out = fuzz::scratch("particles-again.npy");
    fuzz::write_file(in, data, size);
    Packing p;
    if (!fuzz::accepts(in, [&] { io::read_particles_npy(in, p); })) return 0;
    fuzz::check_particles(
        p, out, [](const std::string& path, Packing& q) { io::read_particles_npy(path, q); },
        [](const std::string& path, const Packing& q) { io::write_particles_npy(path, q); });
    return 0;
}
