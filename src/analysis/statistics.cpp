#include "pourpack/statistics.hpp"

#include <array>
#include <cmath>

namespace pourpack {

double student_t_975(std::size_t df) {
    // Exact table for small df; beyond it the Cornish-Fisher expansion in 1/df
    // (error below 1e-6 for df > 30).
    static constexpr std::array<double, 30> table{
        12.706204736174703, 4.302652729749464, 3.182446305284263, 2.776445105197799, 2.570581835636314,
        2.446911851144969,  2.364624251592785, 2.306004135204166, 2.262157162798205, 2.228138851986274,
        2.200985160082949,  2.178812829667228, 2.160368656461013, 2.144786687916926, 2.131449545559323,
        2.119905299221012,  2.109815577833181, 2.100922040241038, 2.093024054408309, 2.085963447265837,
        2.079613844727683,  2.073873067904015, 2.068657610419049, 2.063898561628021, 2.059538552753294,
        2.055529438642871,  2.051830516480283, 2.048407141795244, 2.045229642132703, 2.042272456301238};
    if (df == 0) return 0.0;
    if (df <= table.size()) return table[df - 1];
    const double z = 1.959963984540054, n = static_cast<double>(df);
    const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
    return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

Estimate estimate(const std::vector<double>& v) {
    Estimate e;
    e.count = v.size();
    if (v.empty()) return e;
    double sum = 0.0;
    for (double x : v) sum += x;
    e.mean = sum / static_cast<double>(v.size());
    if (v.size() < 2) return e;
    double ss = 0.0;
    for (double x : v) ss += (x - e.mean) * (x - e.mean);
    e.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
    e.ci95 = student_t_975(v.size() - 1) * e.std / std::sqrt(static_cast<double>(v.size()));
    return e;
}

}  // namespace pourpack
