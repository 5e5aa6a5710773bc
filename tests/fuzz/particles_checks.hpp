// What every particles reader (CSV, .npy) must give for a file it accepts:
// discs or spheres (z only in 3D), finite values and positive radii, and a
// write and read back through the same format that is bit for bit the same.
#pragma once

#include <cmath>
#include <string>

#include "fuzz_support.hpp"
#include "pourpack/packing.hpp"

namespace fuzz {

template <class Read, class Write>
void check_particles(const pourpack::Packing& p, const std::string& again, Read read, Write write) {
    FUZZ_CHECK(p.dimension() == 2 || p.dimension() == 3);
    FUZZ_CHECK(p.x.size() == p.size() && p.y.size() == p.size());
    FUZZ_CHECK(p.z.size() == (p.dimension() == 3 ? p.size() : 0));
    for (std::size_t i = 0; i < p.size(); ++i) {
        FUZZ_CHECK(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.r[i]));
        if (p.dimension() == 3) FUZZ_CHECK(std::isfinite(p.z[i]));
        FUZZ_CHECK(p.r[i] > 0.0);
    }
    write(again, p);
    pourpack::Packing back;
    read(again, back);
    FUZZ_CHECK(back.size() == p.size() && back.dimension() == p.dimension());
    for (std::size_t i = 0; i < p.size(); ++i) {
        FUZZ_CHECK(same(back.x[i], p.x[i]) && same(back.y[i], p.y[i]) && same(back.r[i], p.r[i]));
        if (p.dimension() == 3) FUZZ_CHECK(same(back.z[i], p.z[i]));
    }
}

}  // namespace fuzz
