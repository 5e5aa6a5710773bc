#include "analysis_json.hpp"

#include "text_format.hpp"

#include <cstdio>
#include <string>

namespace pourpack::cli {

nlohmann::json to_json(const AnalysisResult& a) { return nlohmann::json::parse(analysis_json(a)); }

nlohmann::json ensemble_json(const Ensemble& e) { return nlohmann::json::parse(ensemble_results_json(e)); }

nlohmann::json to_json(const DefectReport& d, const LoadedFolder& loaded) {
    return nlohmann::json::parse(defects_json(d, loaded));
}

std::string runs_csv(const Ensemble& e) {
    std::string s = "run,seed,n,packing_fraction,packing_fraction_interior,f_mean,f_min,f_max,packing_fraction_union\n";
    for (const RunRecord& r : e.runs()) {
        const AnalysisResult& a = r.analysis;
        s += format("%zu,%llu,%zu,%.17g,%.17g,%.17g,%u,%u,%.17g\n", r.run + 1, static_cast<unsigned long long>(r.seed),
                    a.n, a.packing_fraction, a.packing_fraction_interior, a.coordination.mean, a.coordination.min,
                    a.coordination.max, a.packing_fraction_union);
    }
    return s;
}

std::string analysis_table(const AnalysisResult& a) {
    std::string s;
    const bool spheres = a.dimension == 3;
    const char* const what = spheres ? "spheres" : "discs";
    s += format("%-27s%zu\n", what, a.n);
    if (a.cylinder)
        s += format("packing fraction           %.4f   (4/3 pi sum r^3 / (pi %g^2 x %g): cylinder)\n", a.packing_fraction,
                    a.cyl_radius, a.height);
    else if (spheres)
        s += format("packing fraction           %.4f   (4/3 pi sum r^3 / (%g x %g x %g))\n", a.packing_fraction, a.width,
                    a.depth, a.height);
    else
        s += format("packing fraction           %.4f   (pi sum r^2 / (%g x %g))\n", a.packing_fraction, a.width, a.height);
    if (a.cylinder)
        s += format("interior packing fraction  %.4f   (window cylinder radius %.4g x %.4g..%.4g, zone %g Rmax)\n",
                    a.packing_fraction_interior, a.window_radius, a.window[4], a.window[5], a.zone);
    else if (spheres)
        s += format("interior packing fraction  %.4f   (window %.4g..%.4g x %.4g..%.4g x %.4g..%.4g, zone %g Rmax)\n",
                    a.packing_fraction_interior, a.window[0], a.window[1], a.window[2], a.window[3], a.window[4],
                    a.window[5], a.zone);
    else
        s += format("interior packing fraction  %.4f   (window %.4g..%.4g x %.4g..%.4g, zone %g Rmax)\n",
                    a.packing_fraction_interior, a.window[0], a.window[1], a.window[2], a.window[3], a.zone);
    s += format("interior coordination      mean %.3f  std %.3f  range %u..%u  over %zu %s\n", a.coordination.mean,
                a.coordination.std, a.coordination.min, a.coordination.max, a.coordination.count, what);
    s += format(spheres ? "all spheres coordination   mean %.3f  range %u..%u\n"
                        : "all discs coordination     mean %.3f  range %u..%u\n",
                a.coordination_all.mean, a.coordination_all.min,
                a.coordination_all.max);
    s += "interior histogram        ";
    for (const auto& [f, c] : a.coordination.histogram) s += format(" f=%u: %zu", f, c);
    s += "\nwall contacts             ";
    const Container box = container_of(a);
    for (const Wall w : walls_of(a.dimension))
        if (!a.cylinder || box.has_wall(w)) s += format(" %s %zu", box.name_of(w), a.wall_contacts[static_cast<std::size_t>(w)]);
    s += "\n";
    for (const RadiusClass& c : a.by_radius)
        s += format("  r in [%.4g, %.4g]: %zu interior %s, mean coordination %.3f\n", c.r_lo, c.r_hi, c.count, what,
                    c.mean_coordination);
    return s;
}

}  // namespace pourpack::cli
