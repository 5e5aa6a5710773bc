// particles.csv (io::read_particles_csv). An accepted file must hold finite
// values and positive radii (discs or spheres), and write back and read back
// bit for bit.
#include <cmath>

#include "fuzz_support.hpp"
#include "pourpack/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("particles.csv");
    static const std::string out = fuzz::scratch("particles-again.csv");
    fuzz::write_file(in, data, size);
    Packing p;
    if (!fuzz::accepts(in, [&] { io::read_particles_csv(in, p); })) return 0;
    // Discs, or spheres (the file's columns say which: z only in 3D).
    FUZZ_CHECK(p.dimension() == 2 || p.dimension() == 3);
    FUZZ_CHECK(p.x.size() == p.size() && p.y.size() == p.size());
    FUZZ_CHECK(p.z.size() == (p.dimension() == 3 ? p.size() : 0));
    for (std::size_t i = 0; i < p.size(); ++i) {
        FUZZ_CHECK(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.r[i]));
        if (p.dimension() == 3) FUZZ_CHECK(std::isfinite(p.z[i]));
        FUZZ_CHECK(p.r[i] > 0.0);
    }
    io::write_particles_csv(out, p);
    Packing back;
    io::read_particles_csv(out, back);
    FUZZ_CHECK(back.size() == p.size() && back.dimension() == p.dimension());
    for (std::size_t i = 0; i < p.size(); ++i) {
        FUZZ_CHECK(fuzz::same(back.x[i], p.x[i]) && fuzz::same(back.y[i], p.y[i]) && fuzz::same(back.r[i], p.r[i]));
        if (p.dimension() == 3) FUZZ_CHECK(fuzz::same(back.z[i], p.z[i]));
    }
    return 0;
}
