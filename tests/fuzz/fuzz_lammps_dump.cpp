// LAMMPS dump (io::read_lammps_dump), the first and the second frame, then
// the loader and the defect report on an accepted file (foreign_checks.hpp).
#include "foreign_checks.hpp"
#include "fuzz_support.hpp"
#include "pourpack/foreign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("particles.dump");
    fuzz::write_file(in, data, size);
    io::ForeignReadOptions second;
    second.frame = 2;
    io::ForeignParticles f;
    if (fuzz::accepts(in, [&] { f = io::read_lammps_dump(in, second); })) fuzz::check_foreign(f);
    if (!fuzz::accepts(in, [&] { f = io::read_lammps_dump(in); })) return 0;
    fuzz::check_foreign(f);
    fuzz::check_loaded(in, f);
    return 0;
}
